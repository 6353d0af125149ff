// The options of a command as data (f3d's options are the model): one table per command
// (CommandSpec) that drives the parsing (names, which take a value, the positional argument),
// the `--help` text and docs/cli.md (`ancf help --markdown`, kept identical by a test), both
// generated from the same rows (HelpText.hpp). Used by every `ancf` command and by `ancf-gui`.
// Header-only, so that the GUI needs no part of the headless command line.
#pragma once
#include <algorithm>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "SceneSpec.hpp"  // editDistance, for "did you mean"

namespace ancf::cli {

/// How an option appears in the usage line.
enum class Use {
  Optional,            ///< [--name VALUE]
  Repeatable,          ///< [--name VALUE ...]
  Required,            ///< --name VALUE
  RequiredRepeatable,  ///< --name VALUE [--name ...]
  OneOf,               ///< one of the command's OneOf options is required: (--png FILE | --movie FILE)
  InsteadOfOperand,    ///< given instead of the positional: (SCENE | --resume DIR)
};

/// One option of a command: "--out" with value "DIR", or a flag (value empty).
struct OptionSpec {
  std::string name;   ///< with its dashes: "--out"
  std::string value;  ///< the value's placeholder ("DIR"); empty: a flag
  std::string doc;    ///< what it does, its values and default: the whole of its description
  Use use = Use::Optional;
};

/// A command's table: its name, positional argument, options and the prose around them.
/// Prose (intro, notes): one paragraph a line, wrapped when printed; a line that begins with
/// a space is kept as it is (a code block in docs/cli.md); `code` marks lose their backticks
/// in --help.
struct CommandSpec {
  std::string program;     ///< "ancf run", "ancf-gui": how messages begin
  std::string positional;  ///< the positional's name in messages ("scene"); empty: none
  std::string summary;     ///< one line, for the command lists of `ancf --help` and docs/cli.md
  std::vector<OptionSpec> options = {};
  std::string intro = {};    ///< what the command does, after the usage line
  std::string notes = {};    ///< after the options: what is about no one option (outputs, exit codes, signals)
  std::string operand = {};  ///< the positional in the usage line; empty: `positional` in capitals
};

/// A command line read against a table: positional words and each option's values (in the
/// order given; a flag has one empty value per occurrence).
struct ParsedArgs {
  std::vector<std::string> positionals;
  std::map<std::string, std::vector<std::string>> values;
  bool has(const std::string& name) const { return values.count(name) > 0; }
  /// The last value given for `name`, or `fallback`.
  std::string value(const std::string& name, const std::string& fallback = "") const {
    const auto it = values.find(name);
    return it == values.end() ? fallback : it->second.back();
  }
  /// Every value given for a repeatable option (--set), in order.
  std::vector<std::string> all(const std::string& name) const {
    const auto it = values.find(name);
    return it == values.end() ? std::vector<std::string>{} : it->second;
  }
};

/// Whether `--help` or `-h` is among the words.
inline bool wantsHelp(const std::vector<std::string>& a) {
  return std::any_of(a.begin(), a.end(), [](const std::string& s) { return s == "--help" || s == "-h"; });
}

/// Read words[first..] against the table; false (with one sentence on err) for an unknown
/// option (with "did you mean"), an option without its value (a word that begins with "--" is
/// the next option, not a value: `--vtk --quiet` is a missing folder), a flag given a value,
/// or a second positional. `--name=value` is the same as `--name value`.
inline bool parseArgs(const CommandSpec& spec, const std::vector<std::string>& words, size_t first, ParsedArgs& out,
                      std::ostream& err) {
  const std::string see = " (see '" + spec.program + " --help')\n";
  for (size_t i = first; i < words.size(); ++i) {
    std::string word = words[i], inlineValue;
    bool hasInline = false;
    if (word.rfind("--", 0) == 0 && word.find('=') != std::string::npos) {
      inlineValue = word.substr(word.find('=') + 1);
      word = word.substr(0, word.find('='));
      hasInline = true;
    }
    const auto opt =
        std::find_if(spec.options.begin(), spec.options.end(), [&](const OptionSpec& o) { return o.name == word; });
    if (opt == spec.options.end() && word.size() > 1 && word[0] == '-') {
      std::string best;
      int bestD = 3;
      for (const OptionSpec& o : spec.options) {
        const int d = editDistance(word, o.name);
        if (d < bestD) bestD = d, best = o.name;
      }
      err << spec.program << ": unknown option " << word << (best.empty() ? "" : "; did you mean " + best + "?") << see;
      return false;
    }
    if (opt == spec.options.end()) {
      if (!out.positionals.empty() || spec.positional.empty()) {
        err << spec.program << ": one " << (spec.positional.empty() ? "argument" : spec.positional)
            << " at a time (got " << (out.positionals.empty() ? "" : out.positionals[0] + " and ") << word << ")" << see;
        return false;
      }
      out.positionals.push_back(word);
      continue;
    }
    if (opt->value.empty()) {
      if (hasInline) {
        err << spec.program << ": " << word << " takes no value" << see;
        return false;
      }
      out.values[word].push_back("");
    } else if (hasInline) {
      out.values[word].push_back(inlineValue);
    } else if (i + 1 < words.size() && words[i + 1].rfind("--", 0) != 0) {
      out.values[word].push_back(words[++i]);
    } else {
      err << spec.program << ": " << word << " needs a value" << see;
      return false;
    }
  }
  return true;
}

}  // namespace ancf::cli
