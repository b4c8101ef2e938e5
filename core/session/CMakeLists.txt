find_package(SQLite3 REQUIRED)
chiro_add_module(session
  SOURCES sqlite_db.cpp project_schema.cpp project.cpp project_setup.cpp
  DEPS chiro::camera chiro::kinematics chiro::video chiro::util SQLite::SQLite3 Eigen3::Eigen)
