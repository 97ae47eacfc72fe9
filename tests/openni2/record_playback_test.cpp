// armsight record of the simulated device, then oni: playback: the same frames, bit for bit.
#include "frame_check.hpp"
#include "sim_env.hpp"

#include "harness/pipeline/sim_frame_source.hpp"
#include "sources/openni2_recorder.hpp"
#include "sources/source_uri.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace armsight {
namespace {

using test::ErrorOf;

// One camera's frames, rendered by the simulator as `armsight run` would.
std::vector<tracker::DepthFrame> SimFrames(const harness::Scenario& s, int camera) {
  harness::SimFrameSource sim(s, {camera});
  std::vector<tracker::DepthFrame> frames;
  while (auto set = sim.Next()) frames.push_back(set->frames.front());
  return frames;
}

TEST(RecordPlayback, EveryFrameOfBothDevicesIsRecordedAndPlaysBackBitIdentical) {
  test::UseSimDevice();
  test::TempDir tmp;
  const std::string out = tmp / "rec.oni";
  const test::CommandResult r = test::RunCommand(test::SimEnvPrefix() + test::Armsight() +
                                                 " record --source openni2:any --out " + out +
                                                 " --speed max --timeout " + test::AllowanceArg(5));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("recorded 7 frame set(s) of 2 camera(s)"), std::string::npos) << r.out;
  // Recorded again: byte for byte the same files. (Two OpenNI2 Recorders in one process corrupt
  // each other's frames: the depth compressor's table is static. One process per device.)
  const test::CommandResult again = test::RunCommand(
      test::SimEnvPrefix() + test::Armsight() + " record --source openni2:any --out " +
      tmp / "again.oni" + " --speed max --timeout " + test::AllowanceArg(5));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const harness::Scenario s = test::LoadSimScenario();
  for (int camera = 0; camera < 2; ++camera) {
    const std::string name = s.cameras[static_cast<size_t>(camera)].name;
    const std::string file = tmp / ("rec/" + name + ".oni");
    ASSERT_TRUE(std::filesystem::exists(file)) << r.out;
    EXPECT_TRUE(test::ReadText(file) == test::ReadText(tmp / ("again/" + name + ".oni")))
        << name << ": two recordings differ";
    const std::vector<tracker::DepthFrame> want = SimFrames(s, camera);
    ASSERT_EQ(static_cast<long>(want.size()), test::kSimFrames);
    sources::SourceOptions o;
    o.speed = 0;
    auto source = sources::OpenFrameSource("oni:" + file, o);
    ASSERT_EQ(source->Cameras().size(), 1u);
    EXPECT_EQ(source->Cameras()[0].name, name);  // the file's stem: the camera's name
    EXPECT_EQ(source->Cameras()[0].intrinsics.width,
              s.cameras[static_cast<size_t>(camera)].intrinsics.width);
    for (long k = 0; k < test::kSimFrames; ++k) {
      const auto set = source->Next();
      ASSERT_TRUE(set) << name << " frame " << k;
      EXPECT_EQ(set->index, k);
      EXPECT_NEAR(set->time, want[static_cast<size_t>(k)].time, 1e-6);
      test::ExpectSameMillimetres(set->frames[0], want[static_cast<size_t>(k)]);
    }
    EXPECT_FALSE(source->Next().has_value()) << "the recording ends after its last frame";
    // Starting at frame 4. (OpenNI2 shares one player between opens of the same file, so the first
    // source goes first.)
    source.reset();
    o.start_frame = 4;
    auto from4 = sources::OpenFrameSource("oni:" + file, o);
    for (long k = 4; k < test::kSimFrames; ++k) {
      const auto set = from4->Next();
      ASSERT_TRUE(set) << name << " frame " << k;
      EXPECT_EQ(set->index, k);
      EXPECT_NEAR(set->time, want[static_cast<size_t>(k)].time, 1e-6);
      test::ExpectSameMillimetres(set->frames[0], want[static_cast<size_t>(k)]);
    }
    EXPECT_FALSE(from4->Next().has_value());
  }

  // Opened, read to its end and closed again and again: OniFile's player thread must not see a
  // closed stream (it crashed in about one of a hundred closes; sources/openni2_devices.cpp).
  for (int i = 0; i < 20; ++i) {
    sources::SourceOptions o;
    o.speed = 0;
    o.timeout_s = test::Allowance(2);
    auto source = sources::OpenFrameSource("oni:" + tmp / "rec/r200_left.oni", o);
    long n = 0;
    while (source->Next()) ++n;
    ASSERT_EQ(n, test::kSimFrames) << "open " << i;
  }

  // A truncated recording (its first 2 kB) and a garbage file: errors naming the file.
  const std::string truncated = tmp / "truncated.oni", garbage = tmp / "garbage.oni";
  {
    std::ifstream in(tmp / "rec/r200_front.oni", std::ios::binary);
    std::vector<char> head(2048);
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    std::ofstream(truncated, std::ios::binary).write(head.data(), in.gcount());
    std::ofstream g(garbage, std::ios::binary);
    for (int i = 0; i < 4096; ++i) g.put(static_cast<char>((i * 7919) & 0xff));
  }
  for (const std::string& bad : {truncated, garbage}) {
    const std::string e = ErrorOf([&] {
      sources::SourceOptions o;
      o.speed = 0;
      o.timeout_s = test::Allowance(2);
      auto source = sources::OpenFrameSource("oni:" + bad, o);
      while (source->Next()) {}
    });
    EXPECT_NE(e.find(bad), std::string::npos) << e;
    EXPECT_NE(e.find("oni:" + bad), std::string::npos) << e;
  }
  // `#NAME` names the camera of a recording whatever the file is called.
  EXPECT_EQ(
      sources::OpenFrameSource("oni:" + (tmp / "rec/r200_left.oni") + "#left")->Cameras()[0].name,
      "left");
  const std::string missing = ErrorOf([&] { sources::OpenFrameSource("oni:" + tmp / "none.oni"); });
  EXPECT_NE(missing.find("recording not found: " + tmp / "none.oni"), std::string::npos) << missing;
}

TEST(RecordPlayback, SeveralDevicesArePlannedAsOneFileEachAndOneProcessRecordsOne) {
  test::UseSimDevice();
  test::TempDir tmp;
  sources::RecordOptions o;
  o.device = "any";
  o.out = tmp / "take.oni";
  const std::vector<sources::RecordTarget> plan = sources::PlanRecording(o);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].camera, "r200_front");
  EXPECT_EQ(plan[0].file, tmp / "take/r200_front.oni");
  EXPECT_EQ(plan[1].camera, "r200_left");
  EXPECT_EQ(plan[1].file, tmp / "take/r200_left.oni");
  EXPECT_EQ(plan[1].uri, test::SimUri("r200_left"));
  EXPECT_EQ(ErrorOf([&] { sources::RecordOni(o); }),
            "openni2:any: 2 devices; one process records one (OpenNI2's depth compressor is not "
            "thread-safe): name one "
            "with openni2:URI, or let `armsight record` start one process per device");
  EXPECT_FALSE(std::filesystem::exists(tmp / "take")) << "nothing written";
  o.device = test::SimUri("r200_left");
  const std::vector<sources::RecordTarget> one = sources::PlanRecording(o);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].file, o.out);
}

}  // namespace
}  // namespace armsight
