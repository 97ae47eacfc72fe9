#include "sources/frame_source.hpp"

#include <set>
#include <stdexcept>

namespace armsight::sources {
namespace {

std::string Names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

/// A source whose frames get the extrinsics of a rig, camera by camera.
class WithExtrinsics : public FrameSource {
 public:
  WithExtrinsics(std::unique_ptr<FrameSource> inner, const std::vector<CameraExtrinsics>& rig,
                 const std::string& rig_name)
      : inner_(std::move(inner)), cameras_(inner_->Cameras()) {
    std::vector<std::string> rig_names, source_names;
    for (const auto& c : rig) rig_names.push_back(c.name);
    for (const auto& c : cameras_) source_names.push_back(c.name);
    for (auto& c : cameras_) {
      const CameraExtrinsics* match = nullptr;
      for (const auto& r : rig) {
        if (r.name == c.name) match = &r;
      }
      if (!match) {
        throw std::invalid_argument(rig_name + " has no camera '" + c.name + "' of the source " +
                                    inner_->Describe() + " (the source's cameras: " +
                                    Names(source_names) + "; the rig's: " + Names(rig_names) + ")");
      }
      c.T_world_camera = match->T_world_camera;
      c.has_extrinsics = true;
    }
  }
  std::string Describe() const override { return inner_->Describe(); }
  const std::vector<SourceCamera>& Cameras() const override { return cameras_; }
  std::optional<double> PeekTime() const override { return inner_->PeekTime(); }
  bool Skip() override { return inner_->Skip(); }
  std::vector<std::string> Notes() const override { return inner_->Notes(); }
  std::optional<FrameSet> Next() override {
    std::optional<FrameSet> set = inner_->Next();
    if (!set) return set;
    for (auto& f : set->frames) {
      for (const auto& c : cameras_) {
        if (c.name == f.camera) f.T_world_camera = c.T_world_camera;
      }
    }
    return set;
  }

 private:
  std::unique_ptr<FrameSource> inner_;
  std::vector<SourceCamera> cameras_;
};

class Combined : public FrameSource {
 public:
  explicit Combined(std::vector<std::unique_ptr<FrameSource>> sources)
      : sources_(std::move(sources)) {
    if (sources_.empty()) throw std::invalid_argument("no frame source given");
    std::set<std::string> names;
    for (const auto& s : sources_) {
      for (const auto& c : s->Cameras()) {
        if (!names.insert(c.name).second) {
          throw std::invalid_argument("two sources have a camera named '" + c.name + "' (" +
                                      Describe() + ")");
        }
        cameras_.push_back(c);
      }
    }
  }
  std::string Describe() const override {
    std::string d;
    for (const auto& s : sources_) d += (d.empty() ? "" : " + ") + s->Describe();
    return d;
  }
  const std::vector<SourceCamera>& Cameras() const override { return cameras_; }
  std::optional<double> PeekTime() const override { return sources_.front()->PeekTime(); }
  std::vector<std::string> Notes() const override {
    std::vector<std::string> notes;
    for (const auto& s : sources_) {
      for (auto& n : s->Notes()) notes.push_back(std::move(n));
    }
    return notes;
  }
  bool Skip() override {
    bool all = true;
    for (auto& s : sources_) all = s->Skip() && all;
    return all;
  }
  std::optional<FrameSet> Next() override {
    std::optional<FrameSet> out;
    for (auto& s : sources_) {
      std::optional<FrameSet> set = s->Next();
      if (!set) return std::nullopt;
      if (!out) {
        out = std::move(set);
      } else {
        for (auto& f : set->frames) out->frames.push_back(std::move(f));
      }
    }
    return out;
  }

 private:
  std::vector<std::unique_ptr<FrameSource>> sources_;
  std::vector<SourceCamera> cameras_;
};

}  // namespace

std::unique_ptr<FrameSource> ApplyExtrinsics(std::unique_ptr<FrameSource> source,
                                             const std::vector<CameraExtrinsics>& rig,
                                             const std::string& rig_name) {
  return std::make_unique<WithExtrinsics>(std::move(source), rig, rig_name);
}

std::unique_ptr<FrameSource> CombineSources(std::vector<std::unique_ptr<FrameSource>> sources) {
  if (sources.size() == 1) return std::move(sources.front());
  return std::make_unique<Combined>(std::move(sources));
}

}  // namespace armsight::sources
