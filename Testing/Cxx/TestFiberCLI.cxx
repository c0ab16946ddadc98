// SPDX-License-Identifier: BSD-3-Clause
// What FiberCLI.h adds to CLI11: the exit status and messages of a bad command line, the
// nearest-name suggestion, finite-number ranges, and the help layout. CLI11's own parsing is
// not retested here.
#include "FiberCLI.h"

#include <gtest/gtest.h>

#include <memory>
#include <sstream>

namespace cli = fibersurfaces::cli;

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
  std::vector<double> Steps;
};

std::unique_ptr<CLI::App> MakeApp(Values& v)
{
  auto app = std::make_unique<CLI::App>("Does things.", "Program");
  cli::Configure(*app);
  app->add_option("--input", v.Inputs, "a file")
    ->type_name("FILE")
    ->allow_extra_args(false)
    ->group("Input");
  app->add_flag("--quick", v.Quick, "fast")->group("Output");
  app->add_option("--dims", v.Dims, "points per axis")
    ->type_name("N")
    ->check(cli::WholeNumbers(2, 1024))
    ->group("Output");
  app->add_option("--segment", v.Segment, "segment")
    ->type_name("S")
    ->check(cli::Numbers(1e-3, 64.0))
    ->group("Output");
  app->add_option("-o,--output", v.Output, "where")->type_name("FILE")->group("Output");
  app->add_option("--table", v.Table, "which table")
    ->type_name("NAME")
    ->check(cli::OneOf({ "sdf", "macrocell" }))
    ->group("Output");
  app->add_option("--steps", v.Steps, "steps")
    ->type_name("S1,S2,...")
    ->delimiter(',')
    ->allow_extra_args(false)
    ->check(cli::Numbers(1e-3, 1.0))
    ->group("Output");
  return app;
}

/// Parses `args`; the exit code (-1: the program goes on) and what went to stderr.
int Parse(CLI::App& app, std::vector<const char*> args, std::string* err = nullptr,
  std::string* out = nullptr)
{
  args.insert(args.begin(), "Program");
  std::ostringstream outStream, errStream;
  int code = -1;
  if (cli::ParseOrReport(
        app, static_cast<int>(args.size()), args.data(), &code, outStream, errStream))
  {
    code = -1;
  }
  if (err)
  {
    *err = errStream.str();
  }
  if (out)
  {
    *out = outStream.str();
  }
  return code;
}

/// The message between "Error: " and ".\nRun Program --help for the options.\n".
std::string Message(const std::string& err)
{
  const std::string head = "Error: ", tail = ".\nRun Program --help for the options.\n";
  if (err.size() < head.size() + tail.size() || err.compare(0, head.size(), head) != 0 ||
    err.compare(err.size() - tail.size(), tail.size(), tail) != 0)
  {
    return "malformed: " + err;
  }
  return err.substr(head.size(), err.size() - head.size() - tail.size());
}
}

TEST(FiberCLI, SplitKeepsEmptyPieces)
{
  EXPECT_EQ(cli::Split("a,,b", ','), (std::vector<std::string>{ "a", "", "b" }));
  EXPECT_EQ(cli::Split("a,", ','), (std::vector<std::string>{ "a", "" }));
  EXPECT_EQ(cli::Split("", ','), (std::vector<std::string>{ "" }));
  EXPECT_EQ(cli::Split("20x30", 'x'), (std::vector<std::string>{ "20", "30" }));
}

TEST(FiberCLI, NumbersAreFiniteAndInRange)
{
  double value = 0.0;
  EXPECT_TRUE(cli::ReadNumber("-2.5", -10.0, 10.0, &value));
  EXPECT_DOUBLE_EQ(value, -2.5);
  for (const char* bad : { "nan", "inf", "", " 1", "1 ", "1x", "11", "1e999" })
  {
    EXPECT_FALSE(cli::ReadNumber(bad, -10.0, 10.0, &value)) << bad;
  }
  EXPECT_EQ(cli::RangeText(0.0, std::numeric_limits<double>::max()), "at least 0");
  EXPECT_EQ(cli::RangeText(1e-3, 64.0), "[0.001, 64]");
}

TEST(FiberCLI, ParsesAndGoesOn)
{
  Values v;
  auto app = MakeApp(v);
  std::string err;
  ASSERT_EQ(Parse(*app,
              { "--quick", "--dims", "32", "--segment=0.5", "-o", "a.png", "--table", "sdf",
                "--input", "x.vti", "--input=y.vti", "--steps", "0.5,0.01,1" },
              &err),
    -1)
    << err;
  EXPECT_TRUE(v.Quick);
  EXPECT_EQ(v.Dims, 32);
  EXPECT_DOUBLE_EQ(v.Segment, 0.5);
  EXPECT_EQ(v.Output, "a.png");
  EXPECT_EQ(v.Table, "sdf");
  EXPECT_EQ(v.Inputs, (std::vector<std::string>{ "x.vti", "y.vti" }));
  EXPECT_EQ(v.Steps, (std::vector<double>{ 0.5, 0.01, 1.0 }));
  EXPECT_EQ(app->count("-o"), 1u); // an alias names the same option
}

TEST(FiberCLI, NegativeNumbersAreValuesNotOptions)
{
  double offset = 0.0;
  CLI::App app("", "Program");
  cli::Configure(app);
  app.add_option("--offset", offset, "offset")->check(cli::Numbers(-10.0, 10.0));
  std::string err;
  ASSERT_EQ(Parse(app, { "--offset", "-2.5" }, &err), -1) << err;
  EXPECT_DOUBLE_EQ(offset, -2.5);
}

TEST(FiberCLI, ErrorsExitWithTwoAndSayWhatIsWrong)
{
  struct Case
  {
    std::vector<const char*> Args;
    std::string Error;
  };
  // The project's own messages; CLI11's (wrong counts, conversions, choices) are only checked
  // for the option's name.
  const Case cases[] = {
    { { "--dimz", "3" }, "unknown option '--dimz' (did you mean --dims?)" },
    { { "--quik" }, "unknown option '--quik' (did you mean --quick?)" },
    { { "--outp", "x" }, "unknown option '--outp' (did you mean --output?)" },
    { { "--inptu=x" }, "unknown option '--inptu' (did you mean --input?)" },
    { { "--zzzzzzz" }, "unknown option '--zzzzzzz'" },
    { { "stray" }, "unexpected argument 'stray' (options start with --)" },
    { { "--output", "--quick" }, "--output needs a value (FILE), not the option --quick" },
    { { "--input", "--dims=3" }, "--input needs a value (FILE), not the option --dims=3" },
    { { "--segment", "nan" }, "--segment: expected a number in [0.001, 64], got 'nan'" },
    { { "--segment", "1e3" }, "--segment: expected a number in [0.001, 64], got '1e3'" },
    { { "--steps", "0.5,2" }, "--steps: expected a number in [0.001, 1], got '2'" },
    { { "--dims" }, "--dims" },
    { { "--dims", "1" }, "--dims" },
    { { "--dims", "abc" }, "--dims" },
    { { "--table", "foo" }, "--table" },
    { { "-o", "a", "--output", "b" }, "--output" },
  };
  for (const Case& c : cases)
  {
    Values v;
    auto app = MakeApp(v);
    std::string err, out;
    EXPECT_EQ(Parse(*app, c.Args, &err, &out), 2) << c.Error;
    const std::string message = Message(err);
    if (c.Error.rfind("--", 0) == 0 && c.Error.find(' ') == std::string::npos)
    {
      EXPECT_EQ(message.rfind(c.Error, 0), 0u) << message;
    }
    else
    {
      EXPECT_EQ(message, c.Error);
    }
    EXPECT_TRUE(out.empty()) << out;
  }
}

TEST(FiberCLI, HelpGoesToStdoutAndExitsWithZero)
{
  Values v;
  auto app = MakeApp(v);
  std::string err, out;
  EXPECT_EQ(Parse(*app, { "--help", "--bogus" }, &err, &out), 0);
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_NE(out.find("Usage: Program"), std::string::npos) << out;
  EXPECT_EQ(Parse(*app, { "--quick", "--quick" }), -1); // a flag twice is harmless
}

TEST(FiberCLI, HelpNamesRangesChoicesAndDefaults)
{
  Values v;
  auto app = MakeApp(v);
  const std::string text = app->help();
  EXPECT_EQ(text.rfind("Does things.\n\n", 0), 0u) << text;
  for (const char* expected : { "  --input FILE          a file (may be repeated)\n", "\nOutput:\n",
         "  --quick               fast\n",
         "  --dims N              points per axis (2..1024; default 64)\n",
         "  --segment S           segment ([0.001, 64]; default 0.25)\n",
         "  -o,--output FILE      where (default out.png)\n",
         "  --table NAME          which table (one of sdf, macrocell)\n",
         "  --steps S1,S2,...     steps ([0.001, 1])\n",
         "  -h,--help             show this help and exit\n" })
  {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "in:\n" << text;
  }
  // Declaration order within a group: --quick before --dims before --table.
  EXPECT_LT(text.find("--quick"), text.find("--dims"));
  EXPECT_LT(text.find("--dims"), text.find("--table"));
}

TEST(FiberCLI, LongHelpIsWrapped)
{
  std::string value;
  CLI::App app(std::string(60, 'd') + " " + std::string(60, 'e'), "P");
  cli::Configure(app);
  app
    .add_option("--a-very-long-option-name", value,
      std::string(30, 'x') + " " + std::string(30, 'y') + " " + std::string(30, 'z'))
    ->type_name("SOME_VALUE");
  std::istringstream lines(app.help());
  std::string line;
  bool ownLine = false;
  while (std::getline(lines, line))
  {
    EXPECT_LE(line.size(), 96u) << line;
    ownLine = ownLine || line == "  --a-very-long-option-name SOME_VALUE";
  }
  EXPECT_TRUE(ownLine) << app.help();
}
