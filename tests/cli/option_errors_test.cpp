// Out-of-range options on the command line: each command refuses them by the flag's
// name (Options::Check()), before it reads or writes anything, and exits 1, not a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_run.h"
#include "tests/support/scene.h"

namespace chiro {
namespace {

using test::Chiro;
using test::CliRun;

// The run failed as a user's error, with exactly this message.
void ExpectRefused(const CliRun& run, const std::string& message) {
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(run.err, "chiro: error: " + message + "\n");
}

TEST(ChiroCliOptions, SynthRefusesObservationAndFlightOptionsByFlag) {
  const std::string dir = test::MakeTempDir();
  ExpectRefused(Chiro("synth --out " + dir + "/a --dropout 1", dir),
                "--dropout must be in [0, 1) (1 would drop every label) (is 1)");
  ExpectRefused(Chiro("synth --out " + dir + "/a --noise-px -0.5", dir),
                "--noise-px must be finite and not negative (is -0.5)");
  ExpectRefused(Chiro("synth --out " + dir + "/a --speed nan", dir), "--speed must be finite (is NaN)");
  EXPECT_FALSE(std::filesystem::exists(dir + "/a")) << "nothing is written before the options are checked";
}

TEST(ChiroCliOptions, SynthRefusesRenderingRealismByFlag) {
  const std::string dir = test::MakeTempDir();
  const std::string synth = "synth --out " + dir + "/a --video ";
  ExpectRefused(Chiro(synth + "--realism fancy", dir), "--realism must be gopro or off (is fancy)");
  ExpectRefused(Chiro(synth + "--blur-scale -1", dir), "--blur-scale must be finite and not negative (is -1)");
  ExpectRefused(Chiro(synth + "--dot-radius 0", dir), "--dot-radius must be finite and positive (is 0)");
  ExpectRefused(Chiro(synth + "--noise-grey 300", dir), "--noise-grey must be in [0, 255] (is 300)");
  ExpectRefused(Chiro(synth + "--distractors -2", dir), "--distractors must be in [0, 1000] (is -2)");
  ExpectRefused(Chiro(synth + "--moving-distractors 2000", dir), "--moving-distractors must be in [0, 1000] (is 2000)");
  const CliRun without_video = Chiro("synth --out " + dir + "/a --dot-radius 2", dir);
  EXPECT_NE(without_video.exit_code, 0);
  EXPECT_NE(without_video.err.find("--dot-radius requires --video"), std::string::npos) << without_video.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a")) << "nothing is written before the options are checked";
}

TEST(ChiroCliOptions, GpdmSampleRefusesHmcOptionsBeforeReadingTheModel) {
  const std::string dir = test::MakeTempDir();
  const std::string sample = "gpdm sample --model " + dir + "/missing.json --out " + dir + "/s.csv";
  ExpectRefused(Chiro(sample + " --samples 0", dir), "--samples must be at least 1 (is 0)");
  ExpectRefused(Chiro(sample + " --burn-in -1", dir), "--burn-in must not be negative (is -1)");
  ExpectRefused(Chiro(sample + " --length -5", dir),
                "--length must not be negative (0: as many frames as the training data) (is -5)");
}

TEST(ChiroCliOptions, ExperimentRefusesNegativePixelNoiseBeforeTracking) {
  const std::string dir = test::MakeTempDir();
  ExpectRefused(Chiro("experiment filters --noise-px -1", dir), "--noise-px must be finite and not negative (is -1)");
}

TEST(ChiroCliOptions, SelfCalRefusesWrongInputCombinationsByFlag) {
  const std::string dir = test::MakeTempDir();
  const std::string selfcal = "calib selfcal --out " + dir + "/c.toml ";
  const std::string mcsc = selfcal + "--points p.dat --idmat i.dat --res r.dat ";
  ExpectRefused(Chiro(selfcal, dir), "give either --points (with --idmat and --res) or --videos");
  ExpectRefused(Chiro(mcsc + "--videos a.mp4", dir), "give either --points (with --idmat and --res) or --videos");
  ExpectRefused(Chiro(selfcal + "--points p.dat --res r.dat", dir),
                "--points needs --idmat and --res (MultiCamSelfCal's IdMat.dat and Res.dat)");
  ExpectRefused(Chiro(selfcal + "--videos a.mp4 --rad 1.rad", dir),
                "--idmat, --res and --rad go with --points, not --videos");
  ExpectRefused(Chiro(mcsc + "--offsets 0,1", dir), "--offsets go with --videos");
  ExpectRefused(Chiro(mcsc + "--wand-length 0.5", dir),
                "--wand-length and --wand-points go together: the length and the frames of its ends");
  ExpectRefused(Chiro(mcsc + "--wand-length 0.5 --wand-points 3 9 12", dir),
                "--wand-points takes pairs of frames, the two ends of each length (3 frames given)");
  ExpectRefused(Chiro(mcsc + "--floor-points 0 4 8", dir), "frames are numbered from 1 (got 0)");
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.toml"));
}

TEST(ChiroCliOptions, SelfCalRefusesAnOutputItCannotNameAndBadCentresBeforeSolving) {
  const std::string dir = test::MakeTempDir();
  const std::string mcsc = "calib selfcal --points p.dat --idmat i.dat --res r.dat ";
  ExpectRefused(Chiro(mcsc + "--out " + dir + "/c.json", dir),
                dir +
                    "/c.json: cannot tell the calibration format from the name; pass --format "
                    "anipose|opencv|dlt|mcsc");
  test::WriteFile(dir + "/centres.dat", "0 0 1\n1 0\n");
  ExpectRefused(Chiro(mcsc + "--out " + dir + "/c.toml --camera-centres " + dir + "/centres.dat", dir),
                dir + "/centres.dat:2: expected a camera centre 'X Y Z', found 2 fields");
  const CliRun plumb = Chiro(mcsc + "--out " + dir + "/c.toml --plumb-line 4", dir);
  EXPECT_NE(plumb.exit_code, 0);
  EXPECT_NE(plumb.err.find("--plumb-line"), std::string::npos) << plumb.err;
}

}  // namespace
}  // namespace chiro
