#include "sources/openni2_recorder.hpp"

#include "sources/openni2_devices.hpp"
#include "sources/openni2_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

namespace armsight::sources {

namespace fs = std::filesystem;

std::vector<RecordTarget> PlanRecording(const RecordOptions& o) {
  const std::string source = "openni2:" + o.device;
  if (o.out.empty()) throw std::invalid_argument("record: no output file");
  OpenNI2Session session;
  const std::vector<std::string> uris = openni2::SelectDevices(o.device, source);
  const fs::path out(o.out);
  std::vector<RecordTarget> targets;
  std::set<std::string> names;
  for (const std::string& uri : uris) {
    const auto d = openni2::OpenDepthDevice(uri, SourceOptions{}, source);
    openni2::MetresPerUnit(d->mode.getPixelFormat(), source, d->camera);
    if (!names.insert(d->camera).second) {
      throw std::invalid_argument(source + ": two devices are called '" + d->camera +
                                  "'; their recordings would be one file (" +
                                  (out.parent_path() / out.stem() / d->camera).string() +
                                  ".oni); record them one at a time with --source openni2:URI");
    }
    const std::string file = uris.size() == 1
                                 ? out.string()
                                 : (out.parent_path() / out.stem() / (d->camera + ".oni")).string();
    targets.push_back({uri, d->camera, file});
  }
  return targets;
}

RecordSummary RecordOni(const RecordOptions& o, const std::function<void(long)>& progress) {
  const std::string source = "openni2:" + o.device;
  if (o.out.empty()) throw std::invalid_argument("record: no output file");
  OpenNI2Session session;
  const std::vector<std::string> uris = openni2::SelectDevices(o.device, source);
  if (uris.size() != 1) {
    throw std::invalid_argument(
        source + ": " + std::to_string(uris.size()) +
        " devices; one process records one (OpenNI2's depth compressor is not thread-safe): "
        "name one with openni2:URI, or let `armsight record` start one process per device");
  }
  RecordSummary sum;
  const auto d = openni2::OpenDepthDevice(uris.front(), SourceOptions{}, source);
  openni2::MetresPerUnit(d->mode.getPixelFormat(), source, d->camera);
  openni2::SetPlaybackSpeed(*d->device, o.speed, source);
  const fs::path out(o.out);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  openni::Recorder recorder;
  if (recorder.create(out.c_str()) != openni::STATUS_OK) {
    throw std::runtime_error(source + ": cannot create the recording " + out.string() + ": " +
                             openni2::LastError());
  }
  if (recorder.attach(*d->depth, false) != openni::STATUS_OK) {
    throw std::runtime_error(source + ": cannot record the depth stream of '" + d->camera +
                             "' into " + out.string() + ": " + openni2::LastError());
  }
  sum.cameras.push_back(d->camera);
  sum.files.push_back(out.string());
  if (recorder.start() != openni::STATUS_OK)
    throw std::runtime_error(source + ": cannot start recording: " + openni2::LastError());
  if (d->depth->start() != openni::STATUS_OK) {
    throw std::runtime_error(source + ": cannot start the depth stream of '" + d->camera +
                             "': " + openni2::LastError());
  }
  // A device that knows where its stream ends (the simulated device) ends the recording there.
  long frames = o.frames;
  int n = -1;
  if (o.frames <= 0 &&
      d->depth->getProperty<int>(openni::STREAM_PROPERTY_NUMBER_OF_FRAMES, &n) ==
          openni::STATUS_OK &&
      n > 0) {
    frames = n;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int timeout_ms = static_cast<int>(std::lround(o.timeout_s * 1000));
  openni::VideoStream* stream = d->depth.get();
  while (frames <= 0 || sum.frames < frames) {
    int ready = -1;
    const openni::Status rc = openni::OpenNI::waitForAnyStream(&stream, 1, &ready, timeout_ms);
    if (rc == openni::STATUS_TIME_OUT) {
      if (frames <= 0) break;  // the end of what the device delivers
      std::ostringstream m;
      m << source << ": no frame for " << o.timeout_s << " s after frame " << sum.frames - 1
        << " (the device stopped delivering)";
      throw std::runtime_error(m.str());
    }
    if (rc != openni::STATUS_OK || ready < 0)
      throw std::runtime_error(source + ": waiting for frames failed: " + openni2::LastError());
    openni::VideoFrameRef f;
    d->depth->readFrame(&f);  // the recorder has it already
    ++sum.frames;
    if (progress) progress(sum.frames);
  }
  d->depth->stop();
  recorder.stop();
  recorder.destroy();  // flushes and closes the file
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace armsight::sources
