// A tool's options as one list of rows: each row's spellings, its value's
// placeholder, its help and the spec that checks it. The parse table and
// the help's option lines are both made from the rows, so that a range is
// written once (in the check) and an alias cannot be missing from either.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "option_table.hpp"

namespace mrt::tools {

template <class Options>
struct OptionRow {
  std::vector<std::string> names;  // the first is the one the help leads with; none: a paragraph
  std::string value_name;          // "N", "FILE"; "" for a switch
  std::string help;                // "{range}" is replaced by `range`; without it, the range is appended
  OptionSpec<Options> spec;
  std::string range;               // what the check accepts, from the spec; "" if nothing to say
};

template <class Options>
OptionRow<Options> option_row(std::vector<std::string> names, std::string value_name, std::string help,
                              OptionSpec<Options> spec) {
  return {std::move(names), std::move(value_name), std::move(help), std::move(spec), ""};
}

template <class Options>
OptionRow<Options> option_row(std::vector<std::string> names, std::string value_name, std::string help,
                              RangedOptionSpec<Options> spec) {
  std::string range = spec.range;
  return {std::move(names), std::move(value_name), std::move(help), OptionSpec<Options>(std::move(spec)),
          std::move(range)};
}

// Text between the option lines (a heading, a paragraph), printed as is.
template <class Options>
OptionRow<Options> help_paragraph(std::string text) {
  return {{}, "", std::move(text), {}, ""};
}

// The parse table of the rows: every spelling of every option. With `seen`,
// each option taken also appends its first spelling there, so that checks
// after the parse can name the options given (an alias as its main name).
template <class Options>
std::map<std::string, OptionSpec<Options>> table_of(const std::vector<OptionRow<Options>> &rows,
                                                   std::vector<std::string> Options::*seen = nullptr) {
  std::map<std::string, OptionSpec<Options>> table;
  for (const OptionRow<Options> &row : rows) {
    if (row.names.empty()) continue;
    OptionSpec<Options> spec = row.spec;
    if (seen) {
      spec.handle = [seen, main = row.names.front(), inner = row.spec.handle](const std::string &v, Options &o) {
        std::string why = inner(v, o);
        if (why.empty()) (o.*seen).push_back(main);
        return why;
      };
    }
    for (const std::string &name : row.names) table[name] = spec;
  }
  return table;
}

namespace detail {

// Appends `text` to `out` wrapped at `width` columns, continuation lines
// indented by `indent`; `column` is where `out`'s last line stands.
inline void wrap_into(std::string &out, size_t column, const std::string &text, size_t indent, size_t width) {
  size_t i = 0;
  bool line_start = true;
  while (i < text.size()) {
    if (text[i] == '\n') {
      out += '\n' + std::string(indent, ' ');
      column = indent;
      line_start = true;
      ++i;
      continue;
    }
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    size_t end = text.find_first_of(" \n", i);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(i, end - i);
    if (!line_start && column + 1 + word.size() > width) {
      out += '\n' + std::string(indent, ' ');
      column = indent;
      line_start = true;
    }
    if (!line_start) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
    line_start = false;
    i = end;
  }
  out += '\n';
}

}  // namespace detail

// The rows as help lines: "  --name, --alias VALUE  help", the help from
// column 24 (below a lead longer than 40) wrapped at 80, each range where its help says "{range}" (or
// appended in parentheses); paragraphs as they are.
template <class Options>
std::string help_of(const std::vector<OptionRow<Options>> &rows) {
  constexpr size_t kHelpColumn = 24, kWidth = 80, kLongLead = 40;
  std::string out;
  for (const OptionRow<Options> &row : rows) {
    if (row.names.empty()) {
      out += row.help;
      continue;
    }
    std::string lead = "  ";
    for (size_t k = 0; k < row.names.size(); ++k) lead += (k ? ", " : "") + row.names[k];
    if (!row.value_name.empty()) lead += " " + row.value_name;
    std::string help = row.help;
    if (!row.range.empty()) {
      const size_t at = help.find("{range}");
      if (at != std::string::npos)
        help.replace(at, 7, row.range);
      else
        help += " (" + row.range + ")";
    }
    out += lead;
    size_t column = lead.size();
    if (column + 2 <= kHelpColumn) {
      out += std::string(kHelpColumn - column, ' ');
      column = kHelpColumn;
    } else if (column > kLongLead) {  // the help would start too far right: below it
      out += '\n' + std::string(kHelpColumn, ' ');
      column = kHelpColumn;
    } else {
      out += "  ";
      column += 2;
    }
    detail::wrap_into(out, column, help, kHelpColumn, kWidth);
  }
  return out;
}

// The help rows every tool ends its option list with: -h/--help and
// --version, which parse_with_table itself answers.
template <class Options>
std::vector<OptionRow<Options>> help_and_version_rows() {
  return {help_paragraph<Options>("  -h, --help            this text\n"
                                  "  --version             the version\n")};
}

}  // namespace mrt::tools
