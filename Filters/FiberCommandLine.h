// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberCommandLine.h
 * @brief The command line of the project's programs (plain C++, header only): options are
 * declared once, with the variable they fill and a line of help, and --help is generated
 * from that list.
 *
 * It lives in Filters, the one module every program (the main program, the editor demo, the
 * benchmarks, the tests) already links, beside the other plain C++ headers shared across
 * layers. It needs only the standard library: no VTK type, no link dependency.
 *
 * @code
 * fibersurfaces::CommandLine cli("FiberFiltersBenchmark", "Wall-clock tables of ...");
 * bool quick = false;
 * int threads = 0;
 * cli.Flag("--quick", "small sizes and few repetitions", &quick);
 * cli.Int("--threads", "N", "vtkSMPTools threads (0: all cores)", &threads, 0, 1024);
 * int exitCode = 0;
 * if (!cli.ParseOrReport(argc, argv, &exitCode))
 * {
 *   return exitCode; // 0 after --help, 2 after an error (both already printed)
 * }
 * @endcode
 *
 * Rules: `--name VALUE` and `--name=VALUE`; names may have aliases ("-o,--output"); "-h" and
 * "--help" are always there. An option given twice is an error unless it was declared
 * repeatable (Strings, or Option(..., repeatable = true)); a flag given twice is harmless.
 * A value that is another known option ("--output --histogram") counts as a missing value.
 * Unknown options are refused with the nearest known name as a suggestion, and arguments
 * that are not options are refused (no program here takes positional arguments).
 */
#ifndef FiberCommandLine_h
#define FiberCommandLine_h

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fibersurfaces
{
class CommandLine
{
public:
  /// Reads one value: returns an empty string when `text` was accepted, else what is wrong
  /// with it (the parser puts the option's name in front: "--size: ...").
  using ValueParser = std::function<std::string(const std::string& text)>;

  enum class Status
  {
    Run,  // parsed; the program goes on
    Help, // --help was given
    Error // GetError() says what was wrong
  };

  /// `program`: the name in the usage line; `description`: what the program does (help text).
  CommandLine(std::string program, std::string description)
    : Program(std::move(program))
    , Description(std::move(description))
  {}

  /// Starts a group of options under a heading in the help ("Input", "Output", ...).
  CommandLine& Section(const std::string& title)
  {
    this->Entries.push_back(Entry{});
    this->Entries.back().Heading = title;
    return *this;
  }

  /// `names` such as "--histogram" or "-o,--output"; takes no value.
  CommandLine& Flag(const std::string& names, const std::string& help, bool* value)
  {
    Entry& e = this->Add(names, "", help);
    e.Parse = [value](const std::string&) {
      *value = true;
      return std::string();
    };
    return *this;
  }

  /// A value read by `parse`. `valueName` is the placeholder in the help ("FILE", "WxH").
  CommandLine& Option(const std::string& names, const std::string& valueName,
    const std::string& help, ValueParser parse, bool repeatable = false)
  {
    Entry& e = this->Add(names, valueName.empty() ? "VALUE" : valueName, help);
    e.Parse = std::move(parse);
    e.Repeatable = repeatable;
    return *this;
  }

  /// Any non-empty text.
  CommandLine& String(const std::string& names, const std::string& valueName,
    const std::string& help, std::string* value)
  {
    const std::string shown = value->empty() ? std::string() : "default " + *value;
    this->Option(names, valueName, Join(help, shown), [value](const std::string& text) {
      if (text.empty())
      {
        return std::string("expected a non-empty value");
      }
      *value = text;
      return std::string();
    });
    return *this;
  }

  /// Non-empty text, repeatable: each occurrence appends.
  CommandLine& Strings(const std::string& names, const std::string& valueName,
    const std::string& help, std::vector<std::string>* values)
  {
    this->Option(
      names, valueName, Join(help, "may be repeated"),
      [values](const std::string& text) {
        if (text.empty())
        {
          return std::string("expected a non-empty value");
        }
        values->push_back(text);
        return std::string();
      },
      true);
    return *this;
  }

  /// A whole number in [lo, hi].
  CommandLine& Int(const std::string& names, const std::string& valueName, const std::string& help,
    int* value, int lo, int hi)
  {
    std::ostringstream shown;
    shown << lo << ".." << hi << "; default " << *value;
    this->Option(names, valueName, Join(help, shown.str()),
      [value, lo, hi](const std::string& text) { return ParseInt(text, lo, hi, value); });
    return *this;
  }

  /// A finite number in [lo, hi].
  CommandLine& Double(const std::string& names, const std::string& valueName,
    const std::string& help, double* value, double lo, double hi)
  {
    std::ostringstream shown;
    shown << Range(lo, hi) << "; default " << *value;
    this->Option(names, valueName, Join(help, shown.str()),
      [value, lo, hi](const std::string& text) { return ParseDouble(text, lo, hi, value); });
    return *this;
  }

  /// A comma-separated list of finite numbers in [lo, hi], appended to `values`.
  CommandLine& Doubles(const std::string& names, const std::string& valueName,
    const std::string& help, std::vector<double>* values, double lo, double hi)
  {
    this->Option(names, valueName, Join(help, "each in " + Range(lo, hi)),
      [values, lo, hi](const std::string& text) {
        for (const std::string& item : Split(text, ','))
        {
          double value = 0.0;
          const std::string error = ParseDouble(item, lo, hi, &value);
          if (!error.empty())
          {
            return error;
          }
          values->push_back(value);
        }
        return std::string();
      });
    return *this;
  }

  /// One of `choices` (compared exactly).
  CommandLine& Choice(const std::string& names, const std::string& valueName,
    const std::string& help, std::string* value, const std::vector<std::string>& choices)
  {
    std::string list;
    for (const std::string& c : choices)
    {
      list += (list.empty() ? "" : ", ") + c;
    }
    const std::string shown =
      "one of " + list + (value->empty() ? std::string() : "; default " + *value);
    this->Option(
      names, valueName, Join(help, shown), [value, choices, list](const std::string& text) {
        if (std::find(choices.begin(), choices.end(), text) == choices.end())
        {
          return "expected one of " + list + ", got '" + text + "'";
        }
        *value = text;
        return std::string();
      });
    return *this;
  }

  /// Parses argv[1..argc-1]. Values already parsed stay set after an error.
  Status Parse(int argc, const char* const argv[])
  {
    this->Error.clear();
    this->Seen.clear();
    for (int i = 1; i < argc; ++i)
    {
      std::string arg = argv[i] ? argv[i] : "";
      std::string value;
      bool haveValue = false;
      const std::size_t equals = arg.find('=');
      if (arg.compare(0, 2, "--") == 0 && equals != std::string::npos)
      {
        value = arg.substr(equals + 1);
        arg = arg.substr(0, equals);
        haveValue = true;
      }
      if (arg == "-h" || arg == "--help")
      {
        return Status::Help;
      }
      if (arg.empty() || arg[0] != '-')
      {
        this->Error = "unexpected argument '" + arg + "' (options start with --)";
        return Status::Error;
      }
      const Entry* entry = this->Find(arg);
      if (!entry)
      {
        this->Error = "unknown option '" + arg + "'";
        const std::string near = this->Nearest(arg);
        if (!near.empty())
        {
          this->Error += " (did you mean " + near + "?)";
        }
        return Status::Error;
      }
      const std::string& name = entry->Names.back(); // the long name, for messages
      if (entry->ValueName.empty())
      {
        if (haveValue)
        {
          this->Error = name + " takes no value";
          return Status::Error;
        }
      }
      else if (!haveValue)
      {
        if (i + 1 >= argc || (argv[i + 1][0] == '-' && this->Find(argv[i + 1])))
        {
          this->Error = name + " needs a value (" + entry->ValueName + ")";
          if (i + 1 < argc)
          {
            this->Error += ", not the option " + std::string(argv[i + 1]);
          }
          return Status::Error;
        }
        value = argv[++i];
      }
      if (!entry->ValueName.empty() && !entry->Repeatable && this->Given(name))
      {
        this->Error = name + " is given twice";
        return Status::Error;
      }
      const std::string why = entry->Parse(value);
      if (!why.empty())
      {
        this->Error = name + ": " + why;
        return Status::Error;
      }
      this->Seen.push_back(name);
    }
    return Status::Run;
  }

  /// Parse(), printing the help on `out` (exit code 0) or the error and a hint on `err`
  /// (exit code 2). True when the program should go on.
  bool ParseOrReport(int argc, const char* const argv[], int* exitCode,
    std::ostream& out = std::cout, std::ostream& err = std::cerr)
  {
    switch (this->Parse(argc, argv))
    {
      case Status::Run:
        *exitCode = 0;
        return true;
      case Status::Help:
        this->PrintHelp(out);
        *exitCode = 0;
        return false;
      case Status::Error:
        break;
    }
    err << "Error: " << this->Error << ".\nRun " << this->Program << " --help for the options.\n";
    *exitCode = 2;
    return false;
  }
  bool ParseOrReport(int argc, char* argv[], int* exitCode, std::ostream& out = std::cout,
    std::ostream& err = std::cerr)
  {
    return this->ParseOrReport(argc, const_cast<const char* const*>(argv), exitCode, out, err);
  }
  Status Parse(int argc, char* argv[])
  {
    return this->Parse(argc, const_cast<const char* const*>(argv));
  }

  /// What was wrong, after Parse returned Error (no "Error:" prefix, no final full stop).
  const std::string& GetError() const { return this->Error; }

  /// Was the option (any of its names) on the command line?
  bool Given(const std::string& name) const
  {
    const Entry* entry = this->Find(name);
    return entry &&
      std::find(this->Seen.begin(), this->Seen.end(), entry->Names.back()) != this->Seen.end();
  }

  /// The help, generated from the declarations in their order.
  void PrintHelp(std::ostream& os) const
  {
    os << "Usage: " << this->Program << " [options]\n\n";
    Wrap(os, this->Description, 0, 0);
    bool headed = false;
    for (const Entry& e : this->Entries)
    {
      if (!e.Heading.empty())
      {
        os << "\n" << e.Heading << ":\n";
        headed = true;
        continue;
      }
      if (!headed)
      {
        os << "\nOptions:\n";
        headed = true;
      }
      this->PrintEntry(os, e.Names, e.ValueName, e.Help);
    }
    this->PrintEntry(os, { "-h", "--help" }, "", "show this help and exit");
  }

  /// "--name": an integer in [lo, hi]; empty when accepted (for ValueParsers).
  static std::string ParseInt(const std::string& text, int lo, int hi, int* value)
  {
    errno = 0;
    char* end = nullptr;
    const long v = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
      ? 0
      : std::strtol(text.c_str(), &end, 10);
    if (!end || *end != '\0' || errno != 0 || v < lo || v > hi)
    {
      std::ostringstream why;
      why << "expected a whole number in " << lo << ".." << hi << ", got '" << text << "'";
      return why.str();
    }
    *value = static_cast<int>(v);
    return std::string();
  }

  /// A finite number in [lo, hi]; empty when accepted.
  static std::string ParseDouble(const std::string& text, double lo, double hi, double* value)
  {
    errno = 0;
    char* end = nullptr;
    const double v = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
      ? 0.0
      : std::strtod(text.c_str(), &end);
    if (!end || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi)
    {
      std::ostringstream why;
      why << "expected a number in " << Range(lo, hi) << ", got '" << text << "'";
      return why.str();
    }
    *value = v;
    return std::string();
  }

  /// Splits at `separator`, keeping empty pieces ("a,,b" gives three).
  static std::vector<std::string> Split(const std::string& text, char separator)
  {
    std::vector<std::string> pieces;
    std::size_t start = 0;
    while (true)
    {
      const std::size_t at = text.find(separator, start);
      pieces.push_back(
        text.substr(start, at == std::string::npos ? std::string::npos : at - start));
      if (at == std::string::npos)
      {
        return pieces;
      }
      start = at + 1;
    }
  }

private:
  struct Entry
  {
    std::string Heading; // non-empty: a section heading, not an option
    std::vector<std::string> Names;
    std::string ValueName; // empty: a flag
    std::string Help;
    ValueParser Parse;
    bool Repeatable = false;
  };

  /// "[lo, hi]", or "at least lo" without an upper bound (hi = the largest double).
  static std::string Range(double lo, double hi)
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

  static std::string Join(const std::string& help, const std::string& note)
  {
    return note.empty() ? help : help + " (" + note + ")";
  }

  Entry& Add(const std::string& names, const std::string& valueName, const std::string& help)
  {
    Entry e;
    e.Names = Split(names, ',');
    // The long name last: messages use it ("-o,--output" reports "--output").
    std::stable_sort(e.Names.begin(), e.Names.end(),
      [](const std::string& a, const std::string& b) { return a.size() < b.size(); });
    e.ValueName = valueName;
    e.Help = help;
    this->Entries.push_back(std::move(e));
    return this->Entries.back();
  }

  const Entry* Find(const std::string& name) const
  {
    for (const Entry& e : this->Entries)
    {
      if (std::find(e.Names.begin(), e.Names.end(), name) != e.Names.end())
      {
        return &e;
      }
    }
    return nullptr;
  }

  /// The known long name closest to `name` (edit distance at most 2, or a prefix of it).
  std::string Nearest(const std::string& name) const
  {
    std::string best;
    std::size_t bestDistance = 3;
    for (const Entry& e : this->Entries)
    {
      for (const std::string& known : e.Names)
      {
        if (known.size() < 3)
        {
          continue;
        }
        std::size_t d = Distance(name, known);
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

  static std::size_t Distance(const std::string& a, const std::string& b)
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
        row[j] =
          std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
        diagonal = above;
      }
    }
    return row[b.size()];
  }

  void PrintEntry(std::ostream& os, const std::vector<std::string>& names,
    const std::string& valueName, const std::string& help) const
  {
    std::string left = "  ";
    for (std::size_t n = 0; n < names.size(); ++n)
    {
      left += (n ? ", " : "") + names[n];
    }
    if (!valueName.empty())
    {
      left += " " + valueName;
    }
    constexpr std::size_t column = 24;
    if (left.size() + 2 > column)
    {
      os << left << "\n";
      left.clear();
    }
    os << left << std::string(column - left.size(), ' ');
    Wrap(os, help, column, column);
  }

  /// Writes `text` in lines of at most 96 columns; the first line continues at `first`
  /// (already written), the others are indented to `indent`.
  static void Wrap(std::ostream& os, const std::string& text, std::size_t first, std::size_t indent)
  {
    constexpr std::size_t width = 96;
    std::istringstream words(text);
    std::string word;
    std::size_t at = first;
    bool lineEmpty = true;
    while (words >> word)
    {
      if (!lineEmpty && at + 1 + word.size() > width)
      {
        os << "\n" << std::string(indent, ' ');
        at = indent;
        lineEmpty = true;
      }
      if (!lineEmpty)
      {
        os << ' ';
        ++at;
      }
      os << word;
      at += word.size();
      lineEmpty = false;
    }
    os << "\n";
  }

  std::string Program;
  std::string Description;
  std::vector<Entry> Entries;
  std::vector<std::string> Seen;
  std::string Error;
};
}

#endif
