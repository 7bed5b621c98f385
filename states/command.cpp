// The operator's command language (design.md's command matrix columns). One line, words
// separated by blanks. Parsing checks only the form; whether a command is allowed now, and
// whether its numbers are within bounds, is the supervisor's call (it logs the refusal).
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "states/types.hpp"

namespace stance::states {

namespace {

constexpr std::string_view kGrammar =
    "stand, sit, lean <posture>, erect, pull <FO|BA|RI|LE> [<pct_bw>], feedback on|off, ack, "
    "estop, controller cop|joint";

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' ||
                               line[i] == '\n')) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '\n') {
      ++i;
    }
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

ParsedCommand error(std::string text) { return ParsedCommand{std::nullopt, std::move(text)}; }

ParsedCommand ok(Command c) { return ParsedCommand{std::move(c), {}}; }

std::string quoted(std::string_view w) {
  std::string s;
  s.reserve(w.size() + 2);
  s += '\'';
  s += w;
  s += '\'';
  return s;
}

// Words after the command word that should not be there.
std::string extra_words(const std::vector<std::string_view>& words, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < words.size(); ++i) {
    if (!s.empty()) s += ' ';
    s += words[i];
  }
  return s;
}

}  // namespace

ParsedCommand parse_command(std::string_view line) {
  const auto words = split_words(line);
  if (words.empty()) return error("empty command (expected one of: " + std::string(kGrammar) + ")");
  const std::string_view word = words[0];

  struct Bare {
    std::string_view word;
    Command::Kind kind;
  };
  constexpr Bare kBare[] = {{"stand", Command::Kind::stand}, {"sit", Command::Kind::sit},
                            {"erect", Command::Kind::erect}, {"ack", Command::Kind::ack},
                            {"estop", Command::Kind::estop}};
  for (const Bare& b : kBare) {
    if (word != b.word) continue;
    if (words.size() > 1) {
      return error(quoted(word) + " takes no arguments, got " + quoted(extra_words(words, 1)));
    }
    Command c;
    c.kind = b.kind;
    return ok(c);
  }

  if (word == "lean") {
    if (words.size() < 2) return error("'lean' needs a posture name, e.g. 'lean forward-right'");
    if (words.size() > 2) {
      return error("'lean' takes one posture name, got extra " + quoted(extra_words(words, 2)));
    }
    Command c;
    c.kind = Command::Kind::lean;
    c.posture = std::string(words[1]);
    return ok(c);
  }

  if (word == "feedback") {
    if (words.size() != 2 || (words[1] != "on" && words[1] != "off")) {
      return error("'feedback' needs 'on' or 'off', got " + quoted(extra_words(words, 1)));
    }
    Command c;
    c.kind = Command::Kind::feedback;
    c.feedback_on = words[1] == "on";
    return ok(c);
  }

  if (word == "controller") {
    const auto mode = words.size() == 2 ? config::parse_controller_mode(words[1]) : std::nullopt;
    if (!mode) return error("'controller' needs 'cop' or 'joint', got " + quoted(extra_words(words, 1)));
    Command c;
    c.kind = Command::Kind::controller;
    c.controller = *mode;
    return ok(c);
  }

  if (word == "pull") {
    if (words.size() < 2 || words.size() > 3) {
      return error("'pull' needs a direction (FO, BA, RI, LE) and optionally a magnitude in % "
                   "body weight, got " + quoted(extra_words(words, 1)));
    }
    const auto direction = parse_pull_direction(words[1]);
    if (!direction) {
      return error("pull direction " + quoted(words[1]) + " is not one of FO, BA, RI, LE");
    }
    Command c;
    c.kind = Command::Kind::pull;
    c.direction = *direction;
    if (words.size() == 2) {
      c.protocol_magnitude = true;
      return ok(c);
    }
    const std::string_view text = words[2];
    double pct = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), pct);
    if (ec == std::errc::result_out_of_range) {
      return error("pull magnitude " + quoted(text) + " must be a finite % body weight");
    }
    if (ec != std::errc{} || end != text.data() + text.size()) {
      return error("pull magnitude " + quoted(text) + " is not a number (% body weight)");
    }
    if (!std::isfinite(pct)) {
      return error("pull magnitude " + quoted(text) + " must be a finite % body weight");
    }
    c.pct_bw = pct;
    return ok(c);
  }

  return error("unknown command " + quoted(word) + " (expected one of: " + std::string(kGrammar) +
               ")");
}

std::string to_string(const Command& c) {
  switch (c.kind) {
    case Command::Kind::stand: return "stand";
    case Command::Kind::sit: return "sit";
    case Command::Kind::lean: return "lean " + c.posture;
    case Command::Kind::erect: return "erect";
    case Command::Kind::feedback: return c.feedback_on ? "feedback on" : "feedback off";
    case Command::Kind::ack: return "ack";
    case Command::Kind::estop: return "estop";
    case Command::Kind::controller: return "controller " + config::to_string(c.controller);
    case Command::Kind::pull: {
      std::string s = "pull ";
      s += to_string(c.direction);
      if (c.protocol_magnitude) return s;
      // Shortest text that reads back to the same double, so the text round-trips.
      char buf[32];
      const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, c.pct_bw);
      if (ec == std::errc{}) {
        s += ' ';
        s.append(buf, end);
      }
      return s;
    }
  }
  return "?";
}

}  // namespace stance::states
