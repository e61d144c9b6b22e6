#include "hybridcat/io/stream_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>

namespace hybridcat::io {
namespace {

constexpr std::string_view kActionsComment = "# actions:";

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

// A field as spreadsheets write it may be quoted ("0.5"); the format's fields hold no commas,
// so the quotes are only taken off.
std::string_view unquote(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"') {
    return trim(field.substr(1, field.size() - 2));
  }
  return field;
}

std::vector<std::string> splitFields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.emplace_back(unquote(trim(line.substr(start, comma - start))));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

Error parseError(const std::string& source, std::size_t line, const std::string& message) {
  return Error{ErrorCode::ParseError, source + ":" + std::to_string(line) + ": " + message};
}

std::string column(std::size_t index, const std::string& name) {
  return "column " + std::to_string(index + 1) + " (" + name + ")";
}

std::string formatValue(double value) {
  char buffer[32];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

// The `rewards` field of one row: "action=reward" entries separated by ';' for the actions
// whose reward is not the default (+1 for the correct action, -1 for any other). `rewards` is
// left empty where every action keeps its default, as the writer then writes nothing, so that
// a row reads back the same. Returns an error message naming what is wrong, or empty.
std::string parseRewards(std::string_view field,
                         const ActionSet& actions,
                         ActionId correct,
                         std::vector<double>& rewards) {
  rewards.clear();
  if (field.empty()) return {};
  rewards.assign(actions.size(), -1.0);
  rewards[correct] = 1.0;
  std::size_t start = 0;
  while (start <= field.size()) {
    const std::size_t end = std::min(field.find(';', start), field.size());
    const std::string_view entry = trim(field.substr(start, end - start));
    start = end + 1;
    if (entry.empty()) continue;
    const std::size_t equals = entry.find('=');
    if (equals == std::string_view::npos) {
      std::string message(1, '\'');
      return message.append(entry).append("' is not action=reward");
    }
    auto action = actions.lookup(trim(entry.substr(0, equals)));
    if (!action) return action.error().message;
    const std::string_view number = trim(entry.substr(equals + 1));
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (number.empty() || ec != std::errc() || ptr != number.data() + number.size() ||
        !(value >= -1.0 && value <= 1.0)) {
      std::string message = "the reward of " + actions.name(*action) + ", '";
      return message.append(number).append("', is not a number in [-1, 1]");
    }
    rewards[*action] = value;
  }
  if (!(rewards[correct] > 0.0)) {
    return "the correct action " + actions.name(correct) + " is rewarded " +
           formatValue(rewards[correct]) + ": the best action is rewarded above 0";
  }
  bool graded = false;
  for (ActionId a = 0; a < rewards.size(); ++a) {
    if (a != correct && !(rewards[a] < rewards[correct])) {
      return actions.name(a) + " is rewarded as well as the correct action " +
             actions.name(correct) + ": the correct action is the best one";
    }
    graded |= rewards[a] != (a == correct ? 1.0 : -1.0);
  }
  if (!graded) rewards.clear();
  return {};
}

}  // namespace

Result<ObjectStream> readStreamCsv(std::istream& in,
                                   const std::string& source,
                                   const ActionSet* actions) {
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> declared_actions;
  // Comment lines before the header; "# actions: a,b,c" declares the action set.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    // A spreadsheet's UTF-8 byte-order mark before the first line is not part of it.
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find('\0') != std::string::npos) {
      return parseError(source, line_number, "holds a NUL byte: not a text file");
    }
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    if (text.front() != '#') {
      have_header = true;
      break;
    }
    if (text.substr(0, kActionsComment.size()) == kActionsComment) {
      for (auto& name : splitFields(text.substr(kActionsComment.size()))) {
        if (!name.empty()) declared_actions.push_back(name);
      }
    }
  }
  if (!have_header) return parseError(source, line_number, "no header row");

  const std::vector<std::string> header = splitFields(trim(line));
  const std::size_t header_line = line_number;
  std::optional<std::size_t> type_column, action_column, rewards_column;
  std::vector<Feature> features;
  // For each value column: (feature index, characteristic index).
  std::map<std::size_t, std::pair<std::size_t, std::size_t>> value_columns;
  std::map<std::string, std::size_t> seen;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    if (name.empty()) return parseError(source, header_line, column(c, "") + " has no name");
    if (!seen.emplace(name, c).second) {
      return parseError(source, header_line, column(c, name) + " appears twice");
    }
    if (name == "type") {
      type_column = c;
      continue;
    }
    if (name == "correct_action") {
      action_column = c;
      continue;
    }
    if (name == "rewards") {
      rewards_column = c;
      continue;
    }
    const std::size_t underscore = name.find('_');
    if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size()) {
      return parseError(
          source, header_line,
          column(c, name) +
              " is neither type, correct_action, rewards nor <feature>_<characteristic>");
    }
    const std::string feature = name.substr(0, underscore);
    const std::string characteristic = name.substr(underscore + 1);
    std::size_t f = 0;
    while (f < features.size() && features[f].name != feature) ++f;
    if (f == features.size()) features.push_back({feature, {}});
    value_columns[c] = {f, features[f].characteristics.size()};
    features[f].characteristics.push_back(characteristic);
  }
  if (!action_column) {
    return parseError(source, header_line, "missing column correct_action");
  }
  if (features.empty()) {
    return parseError(source, header_line, "no <feature>_<characteristic> value columns");
  }
  auto schema = Schema::create(features);
  if (!schema) return parseError(source, header_line, schema.error().message);

  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> row_lines;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find('\0') != std::string::npos) {
      return parseError(source, line_number, "holds a NUL byte: not a text file");
    }
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    rows.push_back(splitFields(text));
    row_lines.push_back(line_number);
    if (rows.back().size() != header.size()) {
      return parseError(source, line_number,
                        "has " + std::to_string(rows.back().size()) + " fields, the header " +
                            std::to_string(header.size()));
    }
    if (rows.back()[*action_column].empty()) {
      return parseError(source, line_number,
                        column(*action_column, "correct_action") + " is empty");
    }
  }

  // Actions: given, declared in the file, or the correct actions in order of appearance.
  std::vector<std::string> action_names;
  if (actions) {
    action_names = actions->names();
  } else if (!declared_actions.empty()) {
    action_names = declared_actions;
  } else {
    for (const auto& row : rows) {
      if (std::find(action_names.begin(), action_names.end(), row[*action_column]) ==
          action_names.end()) {
        action_names.push_back(row[*action_column]);
      }
    }
    if (action_names.empty()) return parseError(source, line_number, "no objects");
  }
  auto action_set = ActionSet::create(action_names);
  if (!action_set) return parseError(source, header_line, action_set.error().message);

  ObjectStream stream{*schema, *action_set, {}};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const std::size_t at = row_lines[r];
    StreamItem item;
    item.values.assign(stream.schema.valueCount(), 0.0);
    for (const auto& [c, where] : value_columns) {
      const std::string& text = row[c];
      double value = 0.0;
      const char* end = text.data() + text.size();
      auto [ptr, ec] = std::from_chars(text.data(), end, value);
      if (text.empty() || ec != std::errc() || ptr != end) {
        return parseError(source, at, column(c, header[c]) + ": '" + text + "' is not a number");
      }
      if (std::isnan(value)) return parseError(source, at, column(c, header[c]) + " is NaN");
      if (!(value >= 0.0 && value <= 1.0)) {
        return parseError(source, at, column(c, header[c]) + ": " + text + " is outside [0, 1]");
      }
      item.values[stream.schema.offset(where.first) + where.second] = value;
    }
    if (type_column) item.type = row[*type_column];
    auto action = stream.actions.lookup(row[*action_column]);
    if (!action) {
      return parseError(source, at,
                        column(*action_column, "correct_action") + ": " + action.error().message);
    }
    item.correct_action = *action;
    if (rewards_column) {
      const std::string problem =
          parseRewards(row[*rewards_column], stream.actions, *action, item.rewards);
      if (!problem.empty()) {
        return parseError(source, at, column(*rewards_column, "rewards") + ": " + problem);
      }
    }
    stream.items.push_back(std::move(item));
  }
  return stream;
}

Result<ObjectStream> readStreamCsvFile(const std::string& path, const ActionSet* actions) {
  std::ifstream in(path);
  if (!in) return Error{ErrorCode::IoError, path + ": cannot open for reading"};
  return readStreamCsv(in, path, actions);
}

void writeStreamCsv(std::ostream& out, const ObjectStream& stream) {
  out << kActionsComment << ' ';
  for (std::size_t a = 0; a < stream.actions.size(); ++a) {
    out << (a ? "," : "") << stream.actions.name(a);
  }
  out << '\n';
  out << "type";
  for (const auto& feature : stream.schema.features()) {
    for (const auto& characteristic : feature.characteristics) {
      out << ',' << feature.name << '_' << characteristic;
    }
  }
  const bool graded = std::any_of(stream.items.begin(), stream.items.end(),
                                  [](const StreamItem& item) { return !item.rewards.empty(); });
  out << ",correct_action" << (graded ? ",rewards" : "") << '\n';
  for (const StreamItem& item : stream.items) {
    out << item.type;
    for (double value : item.values) out << ',' << formatValue(value);
    out << ',' << stream.actions.name(item.correct_action);
    if (graded) {
      out << ',';
      const char* separator = "";
      for (ActionId a = 0; a < item.rewards.size(); ++a) {
        const double standard = a == item.correct_action ? 1.0 : -1.0;
        if (item.rewards[a] == standard) continue;
        out << separator << stream.actions.name(a) << '=' << formatValue(item.rewards[a]);
        separator = ";";
      }
    }
    out << '\n';
  }
}

}  // namespace hybridcat::io
