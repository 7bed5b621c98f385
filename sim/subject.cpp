#include "sim/subject.hpp"

namespace stance::sim {

std::string_view to_string(SubjectModel m) {
  switch (m) {
    case SubjectModel::two_plane: return "two-plane";
    case SubjectModel::three_d: return "3d";
  }
  return "?";
}

std::optional<SubjectModel> parse_subject_model(std::string_view text) {
  if (text == "two-plane") return SubjectModel::two_plane;
  if (text == "3d") return SubjectModel::three_d;
  return std::nullopt;
}

std::string_view to_string(SubjectPhase p) {
  switch (p) {
    case SubjectPhase::seated: return "seated";
    case SubjectPhase::rising: return "rising";
    case SubjectPhase::standing: return "standing";
    case SubjectPhase::lowering: return "lowering";
    case SubjectPhase::fallen: return "fallen";
  }
  return "?";
}

}  // namespace stance::sim
