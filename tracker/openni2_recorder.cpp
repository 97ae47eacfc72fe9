#include "tracker/openni2_recorder.hpp"

#include "tracker/openni2_devices.hpp"
#include "tracker/openni2_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace armsight::tracker {

namespace fs = std::filesystem;

RecordSummary RecordOni(const RecordOptions& o, const std::function<void(long)>& progress) {
  const std::string source = "openni2:" + o.device;
  if (o.out.empty()) throw std::invalid_argument("record: no output file");
  OpenNI2Session session;
  RecordSummary sum;
  std::vector<std::unique_ptr<openni2::DepthDevice>> devices;
  for (const std::string& uri : openni2::SelectDevices(o.device, source)) {
    devices.push_back(openni2::OpenDepthDevice(uri, SourceOptions{}, source));
    openni2::MetresPerUnit(devices.back()->mode.getPixelFormat(), source, devices.back()->camera);
    openni2::SetPlaybackSpeed(*devices.back()->device, o.speed, source);
  }
  const fs::path out(o.out);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  std::vector<std::unique_ptr<openni::Recorder>> recorders;
  for (const auto& d : devices) {
    const std::string file = devices.size() == 1 ? out.string() : (out.parent_path() / out.stem() / (d->camera + ".oni")).string();
    if (devices.size() > 1) fs::create_directories(out.parent_path() / out.stem());
    auto r = std::make_unique<openni::Recorder>();
    if (r->create(file.c_str()) != openni::STATUS_OK) {
      throw std::runtime_error(source + ": cannot create the recording " + file + ": " + openni2::LastError());
    }
    if (r->attach(*d->depth, false) != openni::STATUS_OK) {
      throw std::runtime_error(source + ": cannot record the depth stream of '" + d->camera + "' into " + file + ": " +
                               openni2::LastError());
    }
    sum.cameras.push_back(d->camera);
    sum.files.push_back(file);
    recorders.push_back(std::move(r));
  }
  for (auto& r : recorders) {
    if (r->start() != openni::STATUS_OK) throw std::runtime_error(source + ": cannot start recording: " + openni2::LastError());
  }
  for (auto& d : devices) {
    if (d->depth->start() != openni::STATUS_OK) {
      throw std::runtime_error(source + ": cannot start the depth stream of '" + d->camera + "': " + openni2::LastError());
    }
  }
  // Devices that know where their stream ends (the simulated device) end the recording there.
  long frames = o.frames;
  for (const auto& d : devices) {
    int n = -1;
    if (o.frames <= 0 && d->depth->getProperty<int>(openni::STREAM_PROPERTY_NUMBER_OF_FRAMES, &n) == openni::STATUS_OK && n > 0) {
      frames = frames <= 0 ? n : std::min<long>(frames, n);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const int timeout_ms = static_cast<int>(std::lround(o.timeout_s * 1000));
  bool stopped = false;
  while (!stopped && (frames <= 0 || sum.frames < frames)) {
    std::vector<bool> have(devices.size(), false);
    size_t got = 0;
    while (got < devices.size()) {
      std::vector<openni::VideoStream*> waiting;
      std::vector<size_t> which;
      for (size_t i = 0; i < devices.size(); ++i) {
        if (!have[i]) {
          waiting.push_back(devices[i]->depth.get());
          which.push_back(i);
        }
      }
      int ready = -1;
      const openni::Status rc = openni::OpenNI::waitForAnyStream(waiting.data(), static_cast<int>(waiting.size()), &ready, timeout_ms);
      if (rc == openni::STATUS_TIME_OUT) {
        if (frames <= 0) {
          stopped = true;  // the end of what the devices deliver
          break;
        }
        std::ostringstream m;
        m << source << ": no frame for " << o.timeout_s << " s after frame " << sum.frames - 1 << " (the device stopped delivering)";
        throw std::runtime_error(m.str());
      }
      if (rc != openni::STATUS_OK || ready < 0) throw std::runtime_error(source + ": waiting for frames failed: " + openni2::LastError());
      openni::VideoFrameRef f;
      devices[which[static_cast<size_t>(ready)]]->depth->readFrame(&f);  // the recorder has it already
      have[which[static_cast<size_t>(ready)]] = true;
      ++got;
    }
    if (got == devices.size()) {
      ++sum.frames;
      if (progress) progress(sum.frames);
    }
  }
  for (auto& d : devices) d->depth->stop();
  for (auto& r : recorders) {
    r->stop();
    r->destroy();  // flushes and closes the file
  }
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace armsight::tracker
