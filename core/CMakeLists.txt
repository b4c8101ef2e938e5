# One library per module; each links only the modules below it (docs/architecture.md).
add_subdirectory(util)
add_subdirectory(math)
add_subdirectory(camera)
add_subdirectory(kinematics)
add_subdirectory(gpdm)
add_subdirectory(filter)
add_subdirectory(synth)
add_subdirectory(io)
