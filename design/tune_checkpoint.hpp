#pragma once
// The tune's checkpoint: after every generation the whole state of the search (the population
// with its fitness, the generation count and every evaluation so far), written to a temporary
// file and renamed, so a killed run leaves the last complete generation and resumes from it.
// A resumed run replays the logged evaluations through the algorithm from generation 0 on the
// same seed (no simulation), reaching this state exactly: it ends with the same answer as an
// uninterrupted run.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "design/tune_bfe.hpp"

namespace stance::design {

struct Checkpoint {
  std::string identity;  // what was being tuned; a checkpoint of another tune is refused
  std::size_t generation = 0;
  std::vector<pagmo::vector_double> population_x;
  std::vector<double> population_f;
  EvaluationLog log;  // what a resumed run replays (tune_bfe.hpp's LoggingBfe)
};

// Atomic: the file is either the old checkpoint or the new one. Throws std::runtime_error.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);

// nullopt if the file does not exist; throws std::runtime_error naming the file and the
// problem if it is not a checkpoint.
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file);

// Writes `text` to `file` through a temporary file beside it and a rename.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace stance::design
