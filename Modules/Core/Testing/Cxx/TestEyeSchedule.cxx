// The eyes' schedule (ArticulateEyeSchedule.h): blinks at about the asked
// rate and seeded, the lid's closure over a blink, gaze keyframes between and
// beyond, the default saccades, and eyes.tsv written, read back and refused
// where it is malformed.
#include "ArticulateEyeSchedule.h"
#include "ArticulateTestCheck.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

int TestEyeSchedule(int, char*[])
{
  int failures = 0;
  using namespace articulate;
  // Blinks: 15 a minute over 20 minutes, none closer than a blink's length.
  const std::vector<double> blinks = DrawBlinks(1200.0, 15.0, 3);
  bool spaced = true;
  for (std::size_t i = 1; i < blinks.size(); ++i)
  {
    spaced = spaced && blinks[i] - blinks[i - 1] >= BlinkDuration;
  }
  std::printf("%zu blinks in 20 minutes (15 a minute asked)\n", blinks.size());
  ARTICULATE_CHECK(failures, blinks.size() > 255 && blinks.size() < 345 && spaced, blinks.size() << " blinks");
  ARTICULATE_CHECK(failures, DrawBlinks(60.0, 15.0, 3) == DrawBlinks(60.0, 15.0, 3) && DrawBlinks(60.0, 0.0, 3).empty(),
    "seeded; none at 0 a minute");
  // The lid: closed in 80 ms, shut 50 ms, open in 150 ms.
  const std::vector<double> one{ 1.0 };
  ARTICULATE_CHECK(failures, EyelidClosureAt(0.99, one) == 0.0 && std::abs(EyelidClosureAt(1.04, one) - 0.5) < 1e-9 &&
      EyelidClosureAt(1.1, one) == 1.0 && std::abs(EyelidClosureAt(1.205, one) - 0.5) < 1e-9 &&
      EyelidClosureAt(1.0 + BlinkDuration + 0.01, one) == 0.0, "blink profile");
  // Gaze: linear between keyframes, held beyond, straight ahead without any.
  const std::vector<GazeKeyframe> keys{ { 1.0, 0.0, 0.0 }, { 2.0, 10.0, -4.0 } };
  const GazeKeyframe half = GazeAt(keys, 1.5), before = GazeAt(keys, 0.0), after = GazeAt(keys, 9.0), none = GazeAt({}, 1.0);
  ARTICULATE_CHECK(failures, half.X == 5.0 && half.Y == -2.0 && before.X == 0.0 && after.X == 10.0 && after.Y == -4.0 &&
      none.X == 0.0 && none.Y == 0.0, "gaze at 1.5 s: " << half.X << ", " << half.Y);
  // Saccades: in time order, within the range, every other one back to the centre, a main-sequence duration each.
  const std::vector<GazeKeyframe> saccades = DrawSaccades(60.0, 10.0, 5);
  bool ordered = true, within = true, back = true, timed = true;
  for (std::size_t i = 1; i < saccades.size(); ++i)
  {
    ordered = ordered && saccades[i].Time >= saccades[i - 1].Time;
    within = within && std::abs(saccades[i].X) <= 10.0 && std::abs(saccades[i].Y) <= 5.0;
  }
  for (std::size_t i = 2; i < saccades.size(); i += 2)
  {
    const double amplitude = std::hypot(saccades[i].X - saccades[i - 1].X, saccades[i].Y - saccades[i - 1].Y);
    timed = timed && std::abs(saccades[i].Time - saccades[i - 1].Time - SaccadeDuration(amplitude)) < 1e-9;
    back = back && ((i / 2) % 2 == 0 ? saccades[i].X == 0.0 && saccades[i].Y == 0.0 : true);
  }
  std::printf("%zu gaze keyframes in a minute\n", saccades.size());
  ARTICULATE_CHECK(failures, saccades.size() > 40 && ordered && within && back && timed,
    saccades.size() << " keyframes, ordered " << ordered << ", within " << within << ", back " << back << ", timed " << timed);

  // eyes.tsv: written and read back; malformed rows refused by line.
  const std::string file = std::string(ARTICULATE_TEST_OUTPUT_DIR) + "/eyes.tsv";
  EyeKeyframes eyes;
  eyes.Blinks = { 0.25, 1.5 };
  eyes.Gaze = { { 0.0, 0.0, 0.0 }, { 1.0, 10.0, -5.5 } };
  WriteEyeKeyframes(eyes, file);
  const EyeKeyframes back2 = ReadEyeKeyframes(file);
  ARTICULATE_CHECK(failures, back2.Blinks == eyes.Blinks && back2.Gaze.size() == 2 && back2.Gaze[1].X == 10.0 &&
      back2.Gaze[1].Y == -5.5 && back2.Gaze[1].Time == 1.0, "eyes.tsv round trip");
  for (const auto& bad : { std::make_pair("Kind\tTime\tX\tY\nwink\t1\t\t\n", ":2: kind 'wink' is not blink or gaze"),
         std::make_pair("Kind\tTime\tX\tY\ngaze\t1\tleft\t0\n", ":2: X 'left' is not a number"),
         std::make_pair("Kind\tTime\n", "no column X") })
  {
    std::ofstream(file) << bad.first;
    std::string message;
    try
    {
      ReadEyeKeyframes(file);
    }
    catch (const std::runtime_error& e)
    {
      message = e.what();
    }
    ARTICULATE_CHECK(failures, message.find(bad.second) != std::string::npos, "refused: " << message);
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
