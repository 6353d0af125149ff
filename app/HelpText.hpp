// A command's `--help` and its section of docs/cli.md, both generated from its option table
// (Options.hpp): the usage line from the program, the positional and the options' uses; the
// intro; the options, each with its row's doc; the notes. Header-only, like Options.hpp.
#pragma once
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "Options.hpp"

namespace ancf::cli {

/// The width --help is wrapped to [columns].
constexpr size_t kHelpWidth = 96;

/// Words (unbreakable) set in lines of at most `width` columns: the first line begins with
/// `first`, the others with `indent` spaces; each line ends with '\n'. A word longer than a
/// line stands on its own.
inline std::string wrapWords(const std::vector<std::string>& words, const std::string& first, size_t indent,
                             size_t width = kHelpWidth) {
  std::string out, line = first;
  bool empty = true;  // no word on `line` yet
  for (const std::string& w : words) {
    if (!empty && line.size() + 1 + w.size() > width) {
      out += line + "\n";
      line = std::string(indent, ' ');
      empty = true;
    }
    line += (empty ? "" : " ") + w;
    empty = false;
  }
  return out + line + "\n";
}

/// The words of a text (split at spaces), its `code` marks removed (they are for docs/cli.md).
inline std::vector<std::string> plainWords(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  for (const char c : text + " ") {
    if (c == ' ') {
      if (!w.empty()) words.push_back(w);
      w.clear();
    } else if (c != '`') {
      w += c;
    }
  }
  return words;
}

/// Prose (CommandSpec::intro, notes) for the terminal: each line a wrapped paragraph, a line
/// that begins with a space as it is.
inline std::string helpProse(const std::string& text) {
  std::string out;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    out += line.rfind(' ', 0) == 0 ? line + "\n" : wrapWords(plainWords(line), "", 0);
    start = end + 1;
  }
  return out;
}

/// "--name VALUE", or "--name" for a flag.
inline std::string optionTerm(const OptionSpec& o) { return o.name + (o.value.empty() ? "" : " " + o.value); }

/// The positional as the usage line shows it ("SCENE"), or "(SCENE | --resume DIR)".
inline std::string usageOperand(const CommandSpec& c) {
  std::string operand = c.operand;
  if (operand.empty())
    for (const char ch : c.positional) operand += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const OptionSpec& o : c.options)
    if (o.use == Use::InsteadOfOperand) operand = "(" + operand + " | " + optionTerm(o) + ")";
  return operand;
}

/// The usage line(s): "usage: PROGRAM OPERAND REQUIRED... [OPTIONAL]...", wrapped under the
/// operand; when the optional options would take more than two lines, "[options]" instead.
inline std::string usageText(const CommandSpec& c) {
  std::vector<std::string> required, optional;
  if (!usageOperand(c).empty()) required.push_back(usageOperand(c));
  std::string oneOf;
  for (const OptionSpec& o : c.options) {
    const std::string term = optionTerm(o);
    if (o.use == Use::Optional) optional.push_back("[" + term + "]");
    if (o.use == Use::Repeatable) optional.push_back("[" + term + " ...]");
    if (o.use == Use::Required) required.push_back(term);
    if (o.use == Use::RequiredRepeatable) required.push_back(term + " [" + o.name + " ...]");
    if (o.use == Use::OneOf) {
      if (oneOf.empty()) required.push_back("");  // the group's place, filled below
      oneOf += (oneOf.empty() ? "" : " | ") + term;
    }
  }
  std::replace(required.begin(), required.end(), std::string(), "(" + oneOf + ")");
  required.insert(required.begin(), "usage: " + c.program);
  const size_t indent = required[0].size() + 1;
  std::vector<std::string> all = required;
  all.insert(all.end(), optional.begin(), optional.end());
  const std::string full = wrapWords(all, "", indent);
  if (std::count(full.begin(), full.end(), '\n') <= 2) return full;
  required.push_back("[options]");
  return wrapWords(required, "", indent);
}

/// Terms and their descriptions: "  TERM   description", the descriptions wrapped under one
/// another at a column after the longest term (at most `widest` columns; a longer term stands
/// on a line of its own).
inline std::string termList(const std::vector<std::pair<std::string, std::string>>& items, size_t widest = 22) {
  size_t longest = 0;
  for (const auto& [term, doc] : items) longest = std::max(longest, term.size());
  const size_t column = 2 + std::min(longest, widest) + 2;
  std::string out;
  for (const auto& [term, doc] : items) {
    std::string first = "  " + term;
    if (first.size() + 2 > column) out += first + "\n", first.clear();
    first.resize(column, ' ');
    out += wrapWords(plainWords(doc), first, column);
  }
  return out;
}

/// The `--help` text of a command.
inline std::string commandHelp(const CommandSpec& c) {
  std::string s = usageText(c);
  if (!c.intro.empty()) s += "\n" + helpProse(c.intro);
  if (!c.options.empty()) {
    std::vector<std::pair<std::string, std::string>> items;
    for (const OptionSpec& o : c.options) items.emplace_back(optionTerm(o), o.doc);
    s += "\noptions:\n" + termList(items);
  }
  if (!c.notes.empty()) s += "\n" + helpProse(c.notes);
  return s;
}

/// Prose for markdown: each line a paragraph, the lines that begin with a space a code block.
inline std::string markdownProse(const std::string& text) {
  std::string out;
  bool inCode = false;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    const bool code = line.rfind(' ', 0) == 0;
    if (code != inCode) out += code ? "```\n" : "```\n\n";
    out += line + (code ? "\n" : "\n\n");
    inCode = code;
    start = end + 1;
  }
  return out + (inCode ? "```\n\n" : "");
}

/// The markdown reference of commands (docs/cli.md): the table of commands, then each
/// command's usage, intro, options (from its table) and notes.
inline std::string commandsMarkdown(const std::vector<const CommandSpec*>& specs) {
  std::string s =
      "# Command line\n\n"
      "Generated from the option tables of app/ (`ancf help --markdown`), as each command's `--help` is; a test keeps "
      "this page identical to them.\n"
      "Every option that takes a value also takes it as `--name=value`.\n\n"
      "| command | what it does |\n| --- | --- |\n";
  for (const CommandSpec* c : specs) s += "| `" + c->program + "` | " + c->summary + " |\n";
  auto cell = [](std::string t) {  // a | inside a table cell must be escaped
    for (size_t at = t.find('|'); at != std::string::npos; at = t.find('|', at + 2)) t.insert(at, "\\");
    return t;
  };
  for (const CommandSpec* c : specs) {
    s += "\n## " + c->program + "\n\n```\n" + usageText(*c) + "```\n\n" + markdownProse(c->intro);
    if (!c->options.empty()) {
      s += "| option | meaning |\n| --- | --- |\n";
      for (const OptionSpec& o : c->options) s += "| `" + cell(optionTerm(o)) + "` | " + cell(o.doc) + " |\n";
      s += "\n";
    }
    s += markdownProse(c->notes);
    while (s.size() > 1 && s[s.size() - 1] == '\n' && s[s.size() - 2] == '\n') s.pop_back();
  }
  return s;
}

}  // namespace ancf::cli
