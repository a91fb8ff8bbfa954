// A BubbleTracker to text and back (see bubbles.h), so that a resumed run tracks on exactly: the
// checkpoint carries it. Doubles as C99 hex floats (%a), read back bit for bit.
//
// Format: "fluidbed-bubbles 1", then the settings, the counts, "records N" and one line per
// record: time track area diameter y z aspect cells wall distributor slugging volume (version 3;
// version 2, without volume, is read with volume 0; version 1, without slugging either, with
// slugging 0).
#include "sim/analysis/bubbles.h"
#include "sim/analysis/checks.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sim {

namespace {

constexpr const char* kMagic = "fluidbed-bubbles";
constexpr int kVersion = 3;

std::string hex(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// Reads whitespace-separated values, failing with one message on anything amiss.
class Reader {
 public:
  explicit Reader(const std::string& text) : in_(text) {}
  std::string word() {
    std::string w;
    if (!(in_ >> w)) fail();
    return w;
  }
  double real() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size()) fail();
    return v;
  }
  int integer() {
    const std::string w = word();
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (end != w.c_str() + w.size() || v < -1 || v > 2000000000) fail();
    return static_cast<int>(v);
  }
  void expect(const char* w) {
    if (word() != w) fail();
  }
  [[noreturn]] static void fail() {
    throw std::invalid_argument("bubble tracker: not a saved tracker (or a damaged one)");
  }

 private:
  std::istringstream in_;
};

}  // namespace

std::string BubbleTracker::to_text() const {
  std::ostringstream out;
  out << kMagic << ' ' << kVersion << '\n';
  out << "settings " << hex(settings_.bubble_eps) << ' ' << hex(settings_.radius_cells) << ' '
      << hex(settings_.radius_diameters) << ' ' << settings_.first_track << '\n';
  out << "counts " << snapshots_ << ' ' << next_id_ << ' ' << pockets_ << ' ' << bubbling_ << ' '
      << slugs_ << ' ' << births_ << ' ' << merges_ << ' ' << splits_ << ' ' << eruptions_ << ' '
      << disappearances_ << ' ' << hex(last_time_) << ' ' << hex(cell_) << '\n';
  out << "records " << records_.size() << '\n';
  for (const BubbleRecord& r : records_) {
    const Bubble& b = r.bubble;
    out << hex(r.time) << ' ' << b.track << ' ' << hex(b.area) << ' ' << hex(b.diameter) << ' '
        << hex(b.y) << ' ' << hex(b.z) << ' ' << hex(b.aspect) << ' ' << b.cells << ' '
        << (b.wall ? 1 : 0) << ' ' << (b.distributor ? 1 : 0) << ' ' << (r.slugging ? 1 : 0) << ' '
        << hex(b.volume) << '\n';
  }
  return out.str();
}

BubbleTracker BubbleTracker::from_text(const std::string& text) {
  Reader in(text);
  in.expect(kMagic);
  const int version = in.integer();
  if (version < 1 || version > kVersion) Reader::fail();
  in.expect("settings");
  BubbleTrackerSettings settings;
  settings.bubble_eps = in.real();
  settings.radius_cells = in.real();
  settings.radius_diameters = in.real();
  settings.first_track = in.integer();
  BubbleTracker t(settings);  // checks the settings
  in.expect("counts");
  for (int* n : {&t.snapshots_, &t.next_id_, &t.pockets_, &t.bubbling_, &t.slugs_, &t.births_,
                 &t.merges_, &t.splits_, &t.eruptions_, &t.disappearances_})
    *n = in.integer();
  t.last_time_ = in.real();
  t.cell_ = in.real();
  in.expect("records");
  const int n = in.integer();
  for (int i = 0; i < n; ++i) {
    BubbleRecord r;
    r.time = in.real();
    r.bubble.track = in.integer();
    r.bubble.area = in.real();
    r.bubble.diameter = in.real();
    r.bubble.y = in.real();
    r.bubble.z = in.real();
    r.bubble.aspect = in.real();
    r.bubble.cells = in.integer();
    r.bubble.wall = in.integer() != 0;
    r.bubble.distributor = in.integer() != 0;
    r.slugging = version >= 2 && in.integer() != 0;
    r.bubble.volume = version >= 3 ? in.real() : 0.0;
    t.records_.push_back(r);
  }
  // The last snapshot's bubbles, which the next one links to.
  for (const BubbleRecord& r : t.records_)
    if (r.time == t.last_time_) t.previous_.push_back(r.bubble);
  return t;
}

}  // namespace sim
