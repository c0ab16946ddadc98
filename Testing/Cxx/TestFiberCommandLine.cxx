// SPDX-License-Identifier: BSD-3-Clause
// The programs' command line parser: values, errors and the generated help.
#include "FiberCommandLine.h"

#include <gtest/gtest.h>

#include <sstream>

using fibersurfaces::CommandLine;

namespace
{
struct Values
{
  bool Quick = false;
  int Dims = 64;
  double Segment = 0.25;
  std::string Output = "out.png";
  std::string Table;
  std::vector<std::string> Inputs;
  int Width = 0, Height = 0;
};

CommandLine MakeParser(Values& v)
{
  CommandLine cli("Program", "Does things.");
  cli.Section("Input");
  cli.Strings("--input", "FILE", "a file", &v.Inputs);
  cli.Section("Output");
  cli.Flag("--quick", "fast", &v.Quick);
  cli.Int("--dims", "N", "points per axis", &v.Dims, 2, 1024);
  cli.Double("--segment", "S", "segment", &v.Segment, 1e-3, 64.0);
  cli.String("-o,--output", "FILE", "where", &v.Output);
  cli.Choice("--table", "NAME", "which table", &v.Table, { "sdf", "macrocell" });
  cli.Option("--size", "WxH", "image size", [&v](const std::string& text) {
    const auto wh = CommandLine::Split(text, 'x');
    if (wh.size() != 2 || !CommandLine::ParseInt(wh[0], 1, 100, &v.Width).empty() ||
      !CommandLine::ParseInt(wh[1], 1, 100, &v.Height).empty())
    {
      return std::string("expected WxH");
    }
    return std::string();
  });
  return cli;
}

CommandLine::Status Parse(CommandLine& cli, std::vector<const char*> args)
{
  args.insert(args.begin(), "Program");
  return cli.Parse(static_cast<int>(args.size()), args.data());
}
}

TEST(CommandLine, ParsesEveryKindOfValue)
{
  Values v;
  CommandLine cli = MakeParser(v);
  ASSERT_EQ(Parse(cli,
              { "--quick", "--dims", "32", "--segment=0.5", "-o", "a.png", "--table", "sdf",
                "--input", "x.vti", "--input=y.vti", "--size", "20x30" }),
    CommandLine::Status::Run)
    << cli.GetError();
  EXPECT_TRUE(v.Quick);
  EXPECT_EQ(v.Dims, 32);
  EXPECT_DOUBLE_EQ(v.Segment, 0.5);
  EXPECT_EQ(v.Output, "a.png");
  EXPECT_EQ(v.Table, "sdf");
  EXPECT_EQ(v.Inputs, (std::vector<std::string>{ "x.vti", "y.vti" }));
  EXPECT_EQ(v.Width, 20);
  EXPECT_EQ(v.Height, 30);
  EXPECT_TRUE(cli.Given("--output"));
  EXPECT_TRUE(cli.Given("-o")); // an alias names the same option
  EXPECT_EQ(Parse(cli, {}), CommandLine::Status::Run);
  EXPECT_FALSE(cli.Given("--output")); // each Parse starts afresh
}

TEST(CommandLine, NegativeNumbersAreValuesNotOptions)
{
  double value = 0.0;
  CommandLine cli("P", "");
  cli.Double("--offset", "X", "offset", &value, -10.0, 10.0);
  ASSERT_EQ(Parse(cli, { "--offset", "-2.5" }), CommandLine::Status::Run) << cli.GetError();
  EXPECT_DOUBLE_EQ(value, -2.5);
}

TEST(CommandLine, ListsOfNumbers)
{
  std::vector<double> values;
  CommandLine cli("P", "");
  cli.Doubles("--steps", "S1,S2,...", "steps", &values, 1e-3, 1.0);
  ASSERT_EQ(Parse(cli, { "--steps", "0.5,0.01,1" }), CommandLine::Status::Run) << cli.GetError();
  EXPECT_EQ(values, (std::vector<double>{ 0.5, 0.01, 1.0 }));
  EXPECT_EQ(Parse(cli, { "--steps", "0.5,2" }), CommandLine::Status::Error);
  EXPECT_EQ(cli.GetError(), "--steps: expected a number in [0.001, 1], got '2'");
  EXPECT_EQ(Parse(cli, { "--steps", "0.5,,0.1" }), CommandLine::Status::Error);
  EXPECT_EQ(cli.GetError(), "--steps: expected a number in [0.001, 1], got ''");
}

TEST(CommandLine, ErrorsSayWhatIsWrong)
{
  struct Case
  {
    std::vector<const char*> Args;
    std::string Error;
  };
  const Case cases[] = {
    { { "--dimz", "3" }, "unknown option '--dimz' (did you mean --dims?)" },
    { { "--quik" }, "unknown option '--quik' (did you mean --quick?)" },
    { { "--outp", "x" }, "unknown option '--outp' (did you mean --output?)" },
    { { "--zzzzzzz" }, "unknown option '--zzzzzzz'" },
    { { "stray" }, "unexpected argument 'stray' (options start with --)" },
    { { "--dims" }, "--dims needs a value (N)" },
    { { "--output", "--quick" }, "--output needs a value (FILE), not the option --quick" },
    { { "--dims", "abc" }, "--dims: expected a whole number in 2..1024, got 'abc'" },
    { { "--dims", "12x" }, "--dims: expected a whole number in 2..1024, got '12x'" },
    { { "--dims", "1" }, "--dims: expected a whole number in 2..1024, got '1'" },
    { { "--dims", "99999999999999999999" },
      "--dims: expected a whole number in 2..1024, got '99999999999999999999'" },
    { { "--segment", "nan" }, "--segment: expected a number in [0.001, 64], got 'nan'" },
    { { "--segment", "" }, "--segment: expected a number in [0.001, 64], got ''" },
    { { "--table", "foo" }, "--table: expected one of sdf, macrocell, got 'foo'" },
    { { "--quick=1" }, "--quick takes no value" },
    { { "-o", "a", "--output", "b" }, "--output is given twice" },
    { { "--output=" }, "--output: expected a non-empty value" },
    { { "--size", "3" }, "--size: expected WxH" },
  };
  for (const Case& c : cases)
  {
    Values v;
    CommandLine cli = MakeParser(v);
    EXPECT_EQ(Parse(cli, c.Args), CommandLine::Status::Error) << c.Error;
    EXPECT_EQ(cli.GetError(), c.Error);
  }
}

TEST(CommandLine, FlagsMayRepeatAndHelpWins)
{
  Values v;
  CommandLine cli = MakeParser(v);
  EXPECT_EQ(Parse(cli, { "--quick", "--quick" }), CommandLine::Status::Run);
  EXPECT_EQ(Parse(cli, { "--dims", "3", "-h" }), CommandLine::Status::Help);
  EXPECT_EQ(Parse(cli, { "--help", "--bogus" }), CommandLine::Status::Help);
}

TEST(CommandLine, ReportPrintsAndSetsTheExitCode)
{
  Values v;
  CommandLine cli = MakeParser(v);
  std::ostringstream out, err;
  int code = -1;
  const char* bad[] = { "Program", "--dims", "0" };
  EXPECT_FALSE(cli.ParseOrReport(3, bad, &code, out, err));
  EXPECT_EQ(code, 2);
  EXPECT_EQ(err.str(),
    "Error: --dims: expected a whole number in 2..1024, got '0'.\n"
    "Run Program --help for the options.\n");
  EXPECT_TRUE(out.str().empty());

  const char* help[] = { "Program", "--help" };
  std::ostringstream out2, err2;
  EXPECT_FALSE(cli.ParseOrReport(2, help, &code, out2, err2));
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(err2.str().empty());
  EXPECT_FALSE(out2.str().empty());

  const char* good[] = { "Program", "--quick" };
  EXPECT_TRUE(cli.ParseOrReport(2, good, &code, out, err));
  EXPECT_EQ(code, 0);
}

TEST(CommandLine, HelpIsGeneratedFromTheDeclarations)
{
  Values v;
  CommandLine cli = MakeParser(v);
  std::ostringstream help;
  cli.PrintHelp(help);
  const std::string text = help.str();
  EXPECT_EQ(text.rfind("Usage: Program [options]\n\nDoes things.\n\nInput:\n", 0), 0u) << text;
  for (const char* expected : { "  --input FILE          a file (may be repeated)\n", "\nOutput:\n",
         "  --quick               fast\n",
         "  --dims N              points per axis (2..1024; default 64)\n",
         "  --segment S           segment ([0.001, 64]; default 0.25)\n",
         "  -o, --output FILE     where (default out.png)\n",
         "  --table NAME          which table (one of sdf, macrocell)\n",
         "  -h, --help            show this help and exit\n" })
  {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "in:\n" << text;
  }
  // Declaration order: --quick before --dims before --table.
  EXPECT_LT(text.find("--quick"), text.find("--dims"));
  EXPECT_LT(text.find("--dims"), text.find("--table"));
}

TEST(CommandLine, LongHelpIsWrappedAndLongNamesGetTheirOwnLine)
{
  std::string value;
  CommandLine cli("P", "");
  cli.String("--a-very-long-option-name", "SOME_VALUE",
    std::string(30, 'x') + " " + std::string(30, 'y') + " " + std::string(30, 'z'), &value);
  std::ostringstream help;
  cli.PrintHelp(help);
  std::istringstream lines(help.str());
  std::string line;
  bool ownLine = false;
  while (std::getline(lines, line))
  {
    EXPECT_LE(line.size(), 96u) << line;
    ownLine = ownLine || line == "  --a-very-long-option-name SOME_VALUE";
  }
  EXPECT_TRUE(ownLine) << help.str();
}
