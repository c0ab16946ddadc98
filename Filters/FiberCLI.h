// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberCLI.h
 * @brief What the project's programs add to CLI11 (ParaView's VTK::cli11, header only): the
 * exit status and messages of a bad command line, finite-number and whole-number ranges, and
 * a help layout that names each option's range and default.
 *
 * CLI11 parses; this header keeps what the programs promised before they used it:
 *  - a bad command line exits with status 2 and "Error: <what>.\nRun <program> --help for the
 *    options." (CLI11's own exit codes are 105..114; the main program's tests expect 2);
 *  - a mistyped option names the nearest known one ("unknown option '--inptu' (did you mean
 *    --input?)"): CLI11 2.0 only lists the arguments it did not expect;
 *  - a value that is another option ("--output --histogram") is refused: CLI11 takes any
 *    next argument as the value of an option that needs one;
 *  - numbers must be finite: CLI::Range lets "nan" through (every comparison with NaN is
 *    false).
 *
 * @code
 * CLI::App app("Wall-clock tables of ...", "FiberFiltersBenchmark");
 * fibersurfaces::cli::Configure(app);
 * bool quick = false;
 * int threads = 0;
 * app.add_flag("--quick", quick, "small sizes and few repetitions");
 * app.add_option("--threads", threads, "vtkSMPTools threads (0: all cores)")
 *   ->type_name("N")
 *   ->check(fibersurfaces::cli::WholeNumbers(0, 1024));
 * int exitCode = 0;
 * if (!fibersurfaces::cli::ParseOrReport(app, argc, argv, &exitCode))
 * {
 *   return exitCode; // 0 after --help, 2 after an error (both already printed)
 * }
 * @endcode
 */
#ifndef FiberCLI_h
#define FiberCLI_h

// VTK's wrapping tools parse every header of the module and cannot read try/catch; nothing
// here is for the wrappers.
#ifndef __VTK_WRAP__

#include "vtk_cli11.h"

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fibersurfaces
{
namespace cli
{
/// Splits at `separator`, keeping empty pieces ("a,,b" gives three, "a," two): a value with a
/// piece missing is then refused rather than read as a shorter list.
inline std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t at = text.find(separator, start);
    pieces.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos)
    {
      return pieces;
    }
    start = at + 1;
  }
}

/// "[lo, hi]", or "at least lo" without an upper bound (hi = the largest double).
inline std::string RangeText(double lo, double hi)
{
  std::ostringstream text;
  if (hi >= std::numeric_limits<double>::max())
  {
    text << "at least " << lo;
  }
  else
  {
    text << "[" << lo << ", " << hi << "]";
  }
  return text.str();
}

/// A finite number in [lo, hi] (the whole text: no trailing characters, no leading space).
inline bool ReadNumber(const std::string& text, double lo, double hi, double* value)
{
  errno = 0;
  char* end = nullptr;
  const double v = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
    ? 0.0
    : std::strtod(text.c_str(), &end);
  if (!end || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi)
  {
    return false;
  }
  *value = v;
  return true;
}

/// Checks each value of an option of doubles: finite and in [lo, hi]. The help shows the range.
inline CLI::Validator Numbers(double lo, double hi)
{
  return CLI::Validator(
    [lo, hi](std::string& text) {
      double value = 0.0;
      return ReadNumber(text, lo, hi, &value)
        ? std::string()
        : "expected a number in " + RangeText(lo, hi) + ", got '" + text + "'";
    },
    RangeText(lo, hi));
}

/// CLI11's range of whole numbers, described as the help shows ranges ("2..1024").
inline CLI::Validator WholeNumbers(int lo, int hi)
{
  return CLI::Range(lo, hi).description(std::to_string(lo) + ".." + std::to_string(hi));
}

/// CLI11's set of allowed texts, described as "one of a, b, c".
inline CLI::Validator OneOf(const std::vector<std::string>& choices)
{
  std::string list;
  for (const std::string& c : choices)
  {
    list += (list.empty() ? "" : ", ") + c;
  }
  return CLI::IsMember(choices).description("one of " + list);
}

/// Levenshtein distance, for the nearest-name suggestion.
inline std::size_t EditDistance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
  {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t above = row[j];
      row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The option name of `app` closest to `name` (edit distance at most 2, or `name` is a prefix
/// of it); empty when none is that close.
inline std::string NearestOption(const CLI::App& app, const std::string& name)
{
  std::string best;
  std::size_t bestDistance = 3;
  for (const CLI::Option* option : app.get_options())
  {
    std::vector<std::string> names;
    for (const std::string& s : option->get_snames())
    {
      names.push_back("-" + s);
    }
    for (const std::string& l : option->get_lnames())
    {
      names.push_back("--" + l);
    }
    for (const std::string& known : names)
    {
      if (known.size() < 3)
      {
        continue;
      }
      std::size_t d = EditDistance(name, known);
      if (name.size() > 3 && known.compare(0, name.size(), name) == 0)
      {
        d = std::min<std::size_t>(d, 1); // "--hist" for "--histogram"
      }
      if (d < bestDistance)
      {
        bestDistance = d;
        best = known;
      }
    }
  }
  return best;
}

/**
 * CLI11's help with the project's layout: an option's range, choices and default follow its
 * description in parentheses ("points per axis (2..1024; default 64)") instead of being
 * appended to the value name, and descriptions are wrapped to 96 columns.
 */
class HelpFormatter : public CLI::Formatter
{
public:
  HelpFormatter() { this->column_width(24); }

  /// Wraps `text` into lines of at most `width` characters, joined by '\n' (CLI11 indents
  /// the lines after a '\n' to the description column).
  static std::string Wrap(const std::string& text, std::size_t width)
  {
    std::istringstream words(text);
    std::string word, out;
    std::size_t lineLength = 0;
    while (words >> word)
    {
      if (lineLength > 0 && lineLength + 1 + word.size() > width)
      {
        out += '\n';
        lineLength = 0;
      }
      else if (lineLength > 0)
      {
        out += ' ';
        ++lineLength;
      }
      out += word;
      lineLength += word.size();
    }
    return out;
  }

  std::string make_description(const CLI::App* app) const override
  {
    return Wrap(app->get_description(), 96) + "\n\n";
  }

  /// The value name alone ("--dims N"); flags have none.
  std::string make_option_opts(const CLI::Option* option) const override
  {
    if (option->get_type_size() == 0)
    {
      return std::string();
    }
    const std::string type = option->get_type_name(); // "N:2..1024": name, then validators
    return " " + type.substr(0, type.find(':'));
  }

  std::string make_option_desc(const CLI::Option* option) const override
  {
    std::vector<std::string> notes;
    const std::string type = option->get_type_name();
    std::size_t at = type.find(':');
    while (at != std::string::npos)
    {
      const std::size_t next = type.find(':', at + 1);
      notes.push_back(type.substr(at + 1, next == std::string::npos ? next : next - at - 1));
      at = next;
    }
    const std::string value = option->get_default_str();
    if (option->get_type_size() != 0 && !value.empty() && value != "[]")
    {
      notes.push_back("default " + value);
    }
    if (option->get_expected_max() > 1 && option->get_delimiter() == '\0')
    {
      notes.push_back("may be repeated");
    }
    std::string text = option->get_description();
    for (std::size_t n = 0; n < notes.size(); ++n)
    {
      text += (n ? "; " : " (") + notes[n];
    }
    if (!notes.empty())
    {
      text += ")";
    }
    return Wrap(text, 96 - 24);
  }
};

/// The programs' settings for `app`: the help layout, every option's default shown, and
/// "-h, --help" described as before.
inline void Configure(CLI::App& app)
{
  app.formatter(std::make_shared<HelpFormatter>());
  app.option_defaults()->always_capture_default();
  app.set_help_flag("-h,--help", "show this help and exit");
}

/// A value that is one of `app`'s option names ("--output --histogram" gives --output the
/// value "--histogram"): the message, else empty.
inline std::string ValueThatIsAnOption(const CLI::App& app)
{
  for (const CLI::Option* option : app.get_options())
  {
    if (option->get_type_size() == 0)
    {
      continue;
    }
    for (const std::string& value : option->results())
    {
      if (value.size() > 1 && value[0] == '-' &&
        app.get_option_no_throw(value.substr(0, value.find('='))))
      {
        return option->get_name() + " needs a value (" +
          option->get_type_name().substr(0, option->get_type_name().find(':')) +
          "), not the option " + value;
      }
    }
  }
  return std::string();
}

/// What was wrong, from CLI11's error and the arguments it could not place.
inline std::string Describe(const CLI::App& app, const CLI::ParseError& error)
{
  if (dynamic_cast<const CLI::ExtrasError*>(&error))
  {
    for (const std::string& arg : app.remaining())
    {
      if (arg.size() > 1 && arg[0] == '-')
      {
        const std::string name = arg.substr(0, arg.find('='));
        const std::string nearest = NearestOption(app, name);
        return "unknown option '" + name + "'" +
          (nearest.empty() ? std::string() : " (did you mean " + nearest + "?)");
      }
    }
    if (!app.remaining().empty())
    {
      return "unexpected argument '" + app.remaining().front() + "' (options start with --)";
    }
  }
  return error.what();
}

/**
 * Parses argv with `app`. True when the program should go on; else *exitCode is 0 after
 * --help (printed on `out`) or 2 after an error (printed on `err` with a hint). Values
 * already parsed stay set after an error.
 */
inline bool ParseOrReport(CLI::App& app, int argc, const char* const argv[], int* exitCode,
  std::ostream& out = std::cout, std::ostream& err = std::cerr)
{
  std::string error;
  try
  {
    app.parse(argc, argv);
    error = ValueThatIsAnOption(app);
  }
  catch (const CLI::CallForHelp&)
  {
    out << app.help();
    *exitCode = 0;
    return false;
  }
  catch (const CLI::ParseError& e)
  {
    error = Describe(app, e);
  }
  if (error.empty())
  {
    *exitCode = 0;
    return true;
  }
  err << "Error: " << error << ".\nRun " << app.get_name() << " --help for the options.\n";
  *exitCode = 2;
  return false;
}
inline bool ParseOrReport(CLI::App& app, int argc, char* argv[], int* exitCode,
  std::ostream& out = std::cout, std::ostream& err = std::cerr)
{
  return ParseOrReport(app, argc, const_cast<const char* const*>(argv), exitCode, out, err);
}
} // namespace cli
} // namespace fibersurfaces

#endif // __VTK_WRAP__
#endif
