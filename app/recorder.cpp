#include "app/recorder.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stance::app {

namespace {
void append_number(std::string& out, double v) { fmt::format_to(std::back_inserter(out), "{}", v); }

// Time is an integer count of ns: written as its exact decimal in seconds ("12.34", not the
// double 12.340000000000002), so it reads back as the nearest double of the tick time.
void append_seconds(std::string& out, Nanos t) {
  const bool negative = t < 0;
  const std::uint64_t a = negative ? static_cast<std::uint64_t>(-(t + 1)) + 1 : static_cast<std::uint64_t>(t);
  std::uint64_t frac = a % 1'000'000'000ULL;
  int digits = 9;
  while (digits > 0 && frac % 10 == 0) {
    frac /= 10;
    --digits;
  }
  fmt::format_to(std::back_inserter(out), "{}{}", negative ? "-" : "", a / 1'000'000'000ULL);
  if (digits > 0) fmt::format_to(std::back_inserter(out), ".{:0{}}", frac, digits);
}
// core/sensors.hpp's Joint, in its order, as the joint_err_<dof>_rad columns spell them.
constexpr std::array<std::string_view, kJointCount> kJointNames{
    "trunk_pitch", "r_ankle_pf", "l_ankle_pf", "r_knee_fe", "l_knee_fe",
    "r_hip_fe",    "l_hip_fe",   "r_hip_ab",   "l_hip_ab"};

void append_controller(std::string& out, const TickRecord& r) {
  if (r.blending) {
    out += config::to_string(r.blend_from);
    out.push_back('>');
  }
  out += config::to_string(r.controller);
}
}  // namespace

std::vector<std::string> CsvRecorder::columns(const config::Profile& profile) {
  std::vector<std::string> c{"t_s",        "tick",       "state",      "ramp",
                             "action",     "feedback",   "cop_valid",  "cop_x_mm",
                             "cop_y_mm",   "target_x_mm", "target_y_mm", "c_ap",
                             "c_ml",       "clamped",    "fz_left_n",  "fz_right_n",
                             "walker_x_n", "walker_y_n", "walker_z_n", "pull_n",
                             "pull_dir",   "active_flags"};
  for (const config::Muscle& m : profile.muscles) c.push_back("pw_" + m.name);
  // Issue 14's columns, after the older ones so that a reader by position of those still
  // works: the controller driving the request, and the joint controller's error.
  c.push_back("controller");
  for (const std::string_view j : kJointNames) c.push_back("joint_err_" + std::string(j) + "_rad");
  return c;
}

std::string format_record_row(const TickRecord& r) {
  std::string s;
  s.reserve(256);
  append_seconds(s, r.t);
  fmt::format_to(std::back_inserter(s), ",{},{},{},{},{},{},", r.tick, states::to_string(r.state),
                 r.ramp ? 1 : 0, safety::to_string(r.action), r.feedback_on ? 1 : 0,
                 r.cop_valid ? 1 : 0);
  const double nums[] = {r.cop_mm.x, r.cop_mm.y, r.target_mm.x, r.target_mm.y, r.c_ap, r.c_ml};
  for (double v : nums) {
    append_number(s, v);
    s.push_back(',');
  }
  s += r.clamped ? "1," : "0,";
  const double forces[] = {r.fz_left_n, r.fz_right_n, r.walker_n.x, r.walker_n.y, r.walker_n.z,
                           r.pull_n};
  for (double v : forces) {
    append_number(s, v);
    s.push_back(',');
  }
  if (r.pull_dir) s += to_string(*r.pull_dir);
  s.push_back(',');
  s += r.active_flags;  // ';'-separated names: no comma can appear in it
  for (int pw : r.applied_pw_us) fmt::format_to(std::back_inserter(s), ",{}", pw);
  s.push_back(',');
  append_controller(s, r);
  // Empty (read back as NaN) while no joint reference is held: there is no error to record.
  for (const double e : r.joint_error_rad) {
    s.push_back(',');
    if (r.has_joint_error) append_number(s, e);
  }
  return s;
}

CsvRecorder::CsvRecorder(const std::filesystem::path& file, const config::Profile& profile)
    : path_(file) {
  file_ = std::fopen(file.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot open record file '" + file.string() +
                             "': " + std::strerror(errno));
  }
  std::string header;
  for (const std::string& c : columns(profile)) {
    if (!header.empty()) header.push_back(',');
    header += c;
  }
  header.push_back('\n');
  std::fputs(header.c_str(), file_);
}

CsvRecorder::~CsvRecorder() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvRecorder::write(const TickRecord& r) {
  line_ = format_record_row(r);
  line_.push_back('\n');
  if (std::fputs(line_.c_str(), file_) < 0) {
    throw std::runtime_error("writing record file '" + path_.string() + "' failed");
  }
  std::fflush(file_);
}

void CsvRecorder::close() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (failed || rc != 0) {
    throw std::runtime_error("writing record file '" + path_.string() + "' failed");
  }
}

std::unique_ptr<CsvRecorder> start_recording(const std::filesystem::path& file,
                                             const config::Profile& profile,
                                             const RecordingSidecar& sidecar) {
  auto recorder = std::make_unique<CsvRecorder>(file, profile);
  try {
    write_sidecar(file, sidecar);
  } catch (...) {
    recorder.reset();
    std::error_code ignored;
    std::filesystem::remove(file, ignored);
    throw;
  }
  return recorder;
}

}  // namespace stance::app
