#include "telemetry/telemetry_csv.hpp"

#include <stdexcept>

namespace stance::telemetry {

TelemetryCsv::TelemetryCsv(const std::string& path) : path_(path), out_(path) {
  if (!out_) throw std::runtime_error("cannot write the recording '" + path + "'");
  out_.precision(10);
}

void TelemetryCsv::set_profile(const msg::Profile& profile) {
  if (header_written_) return;  // columns are fixed once the first row is out
  muscle_names_.clear();
  for (const msg::MuscleInfo& m : profile.muscles()) muscle_names_.push_back(m.name().to_string());
}

void TelemetryCsv::write_header(std::size_t channels) {
  out_ << "seq,dropped,t_ns,tick,state,ramp,action,feedback_on,closed_loop,cop_valid,"
          "cop_x_mm,cop_y_mm,target_x_mm,target_y_mm,c_ap,c_ml,clamped,fz_left_n,fz_right_n,"
          "walker_x_n,walker_y_n,walker_z_n,pull_n,pull_direction,active_flags";
  const bool named = muscle_names_.size() == channels;
  for (std::size_t i = 0; i < channels; ++i) {
    out_ << ",pw_" << (named ? muscle_names_[i] : std::to_string(i)) << "_us";
  }
  for (std::size_t i = 0; i < channels; ++i) {
    out_ << ",amp_" << (named ? muscle_names_[i] : std::to_string(i)) << "_ma";
  }
  out_ << '\n';
  channels_ = channels;
  header_written_ = true;
}

void TelemetryCsv::write(const msg::Telemetry& s) {
  if (!header_written_) write_header(s.pw_us().size());
  out_ << s.seq() << ',' << s.dropped() << ',' << s.t_ns() << ',' << s.tick() << ','
       << s.state().c_str() << ',' << int(s.ramp()) << ',' << s.action().c_str() << ','
       << int(s.feedback_on()) << ',' << int(s.closed_loop()) << ',' << int(s.cop_valid()) << ','
       << s.cop_mm().x() << ',' << s.cop_mm().y() << ',' << s.target_mm().x() << ','
       << s.target_mm().y() << ',' << s.c_ap() << ',' << s.c_ml() << ',' << int(s.clamped())
       << ',' << s.fz_left_n() << ',' << s.fz_right_n() << ',' << s.walker_n().x() << ','
       << s.walker_n().y() << ',' << s.walker_n().z() << ',' << s.pull_n() << ','
       << s.pull_direction().c_str() << ',';
  for (std::size_t i = 0; i < s.active_flags().size(); ++i) {
    out_ << (i ? "|" : "") << s.active_flags()[i].c_str();
  }
  // A sample with another channel count than the header (a different controller joined)
  // is padded or cut to the header's columns, so every row has the same width.
  for (std::size_t i = 0; i < channels_; ++i) {
    out_ << ',';
    if (i < s.pw_us().size()) out_ << s.pw_us()[i];
  }
  for (std::size_t i = 0; i < channels_; ++i) {
    out_ << ',';
    if (i < s.amplitude_ma().size()) out_ << s.amplitude_ma()[i];
  }
  out_ << '\n';
  ++rows_;
}

void TelemetryCsv::close() {
  out_.flush();
  if (!out_) throw std::runtime_error("error writing the recording '" + path_ + "'");
  out_.close();
}

}  // namespace stance::telemetry
