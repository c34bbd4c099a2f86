// `thicket fit`: the YAML it prints for a CSV file, and its one-line refusals with their exit codes.
#include "thicket/app/fit_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace thicket::app {
namespace {

struct CommandResult {
  int code = -1;
  std::string out;
  std::string err;
};

CommandResult run(const std::vector<std::string>& arguments) {
  std::ostringstream out, err;
  CommandResult result;
  result.code = fit_command(arguments, out, err);
  result.out = out.str();
  result.err = err.str();
  return result;
}

class FitCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = std::filesystem::temp_directory_path() / ("thicket_fit_command_" + std::string(info->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = directory_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // Eq. 1 with phi_J = 0.58, alpha = 0.9 and 3% noise, with its error column.
  std::string viscosity_csv() const {
    std::mt19937 generator(3u);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::ostringstream text;
    text.precision(12);
    text << "phi,eta_s,err\n";
    for (int i = 0; i < 12; ++i) {
      const double phi = 0.50 + 0.07 * i / 11.0;
      const double eta = 0.9 * std::pow(0.58 - phi, -2.0);
      text << phi << "," << eta * (1.0 + 0.03 * unit(generator)) << "," << 0.03 * eta << "\n";
    }
    return write("viscosity.csv", text.str());
  }

  std::filesystem::path directory_;
};

void expect_one_line(const std::string& message) {
  ASSERT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), message.size() - 1) << message;
}

TEST_F(FitCommand, ViscosityPrintsPhiJAndAlphaAsYaml) {
  const CommandResult result = run({"viscosity", viscosity_csv()});
  ASSERT_EQ(result.code, 0) << result.err;
  const YAML::Node yaml = YAML::Load(result.out);
  EXPECT_EQ(yaml["fit"].as<std::string>(), "viscosity");
  EXPECT_EQ(yaml["rows"].as<int>(), 12);
  EXPECT_EQ(yaml["dof"].as<int>(), 10);
  EXPECT_EQ(yaml["errors"].as<std::string>(), "given");
  const double phi_J = yaml["phi_J"]["value"].as<double>();
  const double phi_J_error = yaml["phi_J"]["stderr"].as<double>();
  EXPECT_GT(phi_J_error, 0.0);
  EXPECT_LT(std::abs(phi_J - 0.58), 3.0 * phi_J_error);
  EXPECT_LT(std::abs(yaml["alpha"]["value"].as<double>() - 0.9), 3.0 * yaml["alpha"]["stderr"].as<double>());
  EXPECT_EQ(yaml["p"]["value"].as<double>(), -2.0);
  EXPECT_TRUE(yaml["p"]["fixed"].as<bool>());
  EXPECT_GE(yaml["chi2"].as<double>(), 0.0);
}

TEST_F(FitCommand, FreeExponentIsFitted) {
  const CommandResult result = run({"viscosity", viscosity_csv(), "--exponent", "free"});
  ASSERT_EQ(result.code, 0) << result.err;
  const YAML::Node yaml = YAML::Load(result.out);
  EXPECT_GT(yaml["p"]["stderr"].as<double>(), 0.0);
  EXPECT_LT(std::abs(yaml["p"]["value"].as<double>() + 2.0), 3.0 * yaml["p"]["stderr"].as<double>());
  EXPECT_EQ(yaml["dof"].as<int>(), 9);
}

TEST_F(FitCommand, ColumnsCanBeRenamedAndTheErrorsLeftOut) {
  const std::string path = write("renamed.csv", "volume_fraction,viscosity\n0.50,140.6\n0.52,250.1\n0.54,562.0\n0.56,2249\n0.57,9001\n");
  const CommandResult result = run({"viscosity", path, "--columns", "volume_fraction,viscosity"});
  ASSERT_EQ(result.code, 0) << result.err;
  const YAML::Node yaml = YAML::Load(result.out);
  EXPECT_EQ(yaml["errors"].as<std::string>(), "scatter");
  EXPECT_NEAR(yaml["phi_J"]["value"].as<double>(), 0.58, 1e-3);
}

TEST_F(FitCommand, ForceDistributionPrintsTheFourParameters) {
  std::ostringstream text;
  text.precision(12);
  text << "theta,pdf\n";
  for (int i = 0; i < 60; ++i) {
    const double theta = 0.025 + 0.08 * i;
    // Table 1, mu = 1e-4, exact: the fit returns the parameters to within its tolerance.
    text << theta << "," << 1.12 * (1.0 - 0.54 * std::exp(-33.0 * theta * theta)) * std::exp(-theta) << "\n";
  }
  const CommandResult result = run({"force-distribution", write("pdf.csv", text.str())});
  ASSERT_EQ(result.code, 0) << result.err;
  const YAML::Node yaml = YAML::Load(result.out);
  EXPECT_NEAR(yaml["a"]["value"].as<double>(), 1.12, 1e-6);
  EXPECT_NEAR(yaml["b"]["value"].as<double>(), 0.54, 1e-6);
  EXPECT_NEAR(yaml["c"]["value"].as<double>(), 33.0, 1e-4);
  EXPECT_NEAR(yaml["beta"]["value"].as<double>(), 1.0, 1e-6);
  // With --dip the same data (a dip, 0 < b < 1) give the same fit, not at the bound.
  const CommandResult dip = run({"force-distribution", write("pdf.csv", text.str()), "--dip"});
  ASSERT_EQ(dip.code, 0) << dip.err;
  const YAML::Node dipped = YAML::Load(dip.out);
  EXPECT_FALSE(dipped["at_bound"].as<bool>());
  EXPECT_NEAR(dipped["b"]["value"].as<double>(), 0.54, 1e-6);
}

TEST_F(FitCommand, FrictionalFractionFitsAlpha) {
  std::ostringstream text;
  text.precision(12);
  text << "sigma,f\n";
  for (int i = 0; i < 10; ++i) {
    const double sigma = 0.1 * std::pow(10.0, i / 3.0);
    text << sigma << "," << std::exp(-1.85 * 2.0 / sigma) << "\n";  // b = 0, beta = 1: f = exp(-alpha sigma*/sigma)
  }
  const CommandResult result =
      run({"frictional-fraction", write("f.csv", text.str()), "--b", "0", "--beta", "1", "--sigma-star", "2"});
  ASSERT_EQ(result.code, 0) << result.err;
  EXPECT_NEAR(YAML::Load(result.out)["alpha"]["value"].as<double>(), 1.85, 1e-8);
}

TEST_F(FitCommand, JammingContactsAndRelationAndDeficitRun) {
  const std::string contacts = write("z.csv", "phi,Z\n0.630,4.60\n0.632,4.68\n0.634,4.76\n0.636,4.84\n0.638,4.92\n0.60,3.0\n");
  CommandResult result = run({"jamming-contacts", contacts, "--phi-j", "0.64"});
  ASSERT_EQ(result.code, 0) << result.err;
  YAML::Node yaml = YAML::Load(result.out);
  EXPECT_EQ(yaml["rows"].as<int>(), 5);  // the row at phi = 0.60 is outside the window
  EXPECT_NEAR(yaml["Z_J"]["value"].as<double>(), 5.0, 1e-9);
  EXPECT_NEAR(yaml["slope"]["value"].as<double>(), 40.0, 1e-6);

  const std::string relation = write("q.csv", "phi_J,Z_J\n0.54407,4.0\n0.58881,4.8\n0.61788,5.42\n0.64981,6.22\n");
  result = run({"jamming-relation", relation});
  ASSERT_EQ(result.code, 0) << result.err;
  EXPECT_NEAR(YAML::Load(result.out)["q"]["value"].as<double>(), 1.676, 0.002);

  const std::string deficit = write("dz.csv", "delta_phi,delta_Z\n0.001,0.008\n0.01,0.08\n0.03,0.24\n0.1,0.4\n");
  result = run({"contact-deficit", deficit, "--max-delta-phi", "0.05"});
  ASSERT_EQ(result.code, 0) << result.err;
  yaml = YAML::Load(result.out);
  EXPECT_EQ(yaml["rows"].as<int>(), 3);
  EXPECT_NEAR(yaml["n"]["value"].as<double>(), 1.0, 1e-9);
}

TEST_F(FitCommand, UsageMistakesExitOne) {
  const std::string data = viscosity_csv();
  for (const std::vector<std::string>& arguments :
       std::vector<std::vector<std::string>>{{},
                                             {"unknown-kind", data},
                                             {"viscosity"},
                                             {"viscosity", data, "--no-such-option"},
                                             {"viscosity", data, "--exponent", "minus-two"},
                                             {"jamming-contacts", data},
                                             {"frictional-fraction", data, "--beta", "1"},
                                             {"viscosity", data, "--columns", "phi"},
                                             {"force-distribution", data, "--dip", "--pure-exponential"}}) {
    const CommandResult result = run(arguments);
    SCOPED_TRACE(result.err);
    EXPECT_EQ(result.code, 1);
    expect_one_line(result.err);
    EXPECT_TRUE(result.out.empty());
  }
  EXPECT_NE(run({"jamming-contacts", data}).err.find("--phi-j"), std::string::npos);
  EXPECT_NE(run({"unknown-kind", data}).err.find("unknown fit kind 'unknown-kind'"), std::string::npos);
}

TEST_F(FitCommand, DataMistakesSayWhere) {
  struct Case {
    std::string file;
    std::string message;
  };
  const std::string missing = (directory_ / "missing.csv").string();
  const std::string bad_number = write("bad.csv", "phi,eta_s\n0.5,140\n0.52,x1\n0.54,560\n");
  const std::string no_column = write("nocol.csv", "phi,eta\n0.5,140\n0.52,250\n0.54,560\n");
  const std::string two_rows = write("two.csv", "phi,eta_s\n0.5,140\n0.52,250\n");
  const std::string zero_error = write("zero.csv", "phi,eta_s,err\n0.5,140,1\n0.52,250,0\n0.54,560,1\n");
  for (const Case& c : {Case{missing, missing + ": cannot open the file"},
                        Case{bad_number, bad_number + ":3:6: column 'eta_s': expected a finite number, got 'x1'"},
                        Case{no_column, no_column + ": no column 'eta_s' (the columns are: phi, eta)"},
                        Case{two_rows, "too few rows: 2 for 2 parameters, need at least 3"},
                        Case{zero_error, zero_error + ":3:10: column 'err': expected a number > 0, got '0'"}}) {
    const CommandResult result = run({"viscosity", c.file});
    // Too few rows reads well but cannot be fitted: the fit's failure (2); the rest is bad input (1).
    EXPECT_EQ(result.code, c.message.rfind("too few rows", 0) == 0 ? 2 : 1) << result.err;
    EXPECT_EQ(result.err, "thicket fit: " + c.message + "\n");
    EXPECT_TRUE(result.out.empty());
  }
}

TEST_F(FitCommand, ANegativeDensityOrVolumeFractionIsRefusedAtItsRow) {
  // A pdf is a density (>= 0) and phi a volume fraction (in (0, 1)): fitted as numbers they gave
  // parameters for data that cannot be.
  const std::string pdf = write("pdf.csv", "theta,pdf\n0.5,0.6\n1.0,-0.4\n1.5,0.2\n2.0,0.1\n");
  CommandResult result = run({"force-distribution", pdf, "--pure-exponential"});
  EXPECT_EQ(result.code, 1) << result.out;
  EXPECT_EQ(result.err, "thicket fit: " + pdf + ":3:5: column 'pdf': expected a number >= 0, got '-0.4'\n");
  const std::string phi = write("phi.csv", "phi,eta_s\n-0.5,140\n0.52,250\n0.54,560\n");
  result = run({"viscosity", phi});
  EXPECT_EQ(result.code, 1) << result.out;
  EXPECT_EQ(result.err,
            "thicket fit: " + phi + ":2:1: column 'phi': expected a volume fraction in (0, 1), got '-0.5'\n");
  EXPECT_EQ(run({"jamming-contacts", phi, "--phi-j", "0.58"}).code, 1);
}

TEST_F(FitCommand, ASweepIndexsRefusedValueIsNamedWhereItIsWrittenAndByItsPoint) {
  // The index of a sweep with a negative volume fraction in its grid and a summary that lacks
  // eta_s: the messages point into index.yaml and the summary, within their lines.
  const std::string index =
      write("index.yaml", "keys: [volume_fraction]\npoints:\n"
                          "  - {name: point-0000, summary: p0.yaml, status: complete, set: {volume_fraction: 0.5}}\n"
                          "  - {name: point-0001, summary: p1.yaml, status: complete, set: {volume_fraction: -0.52}}\n"
                          "  - {name: point-0002, summary: p2.yaml, status: complete, set: {volume_fraction: 0.54}}\n");
  write("p0.yaml", "rheology:\n  eta_s: {mean: 140, stderr: 1}\n");
  write("p1.yaml", "rheology:\n  eta_s: {mean: 250, stderr: 1}\n");
  write("p2.yaml", "rheology:\n  eta_s: {mean: -560, stderr: 1}\n");
  // "thicket fit: FILE:LINE:COLUMN: ..." -> the text of FILE at LINE, COLUMN starts with `value`.
  const auto points_at = [](const std::string& message, const std::string& value) {
    const std::string located = message.substr(std::string("thicket fit: ").size());
    const std::size_t end_of_file = located.find(".yaml:") + 5;
    const int line = std::stoi(located.substr(end_of_file + 1));
    const int column = std::stoi(located.substr(located.find(':', end_of_file + 1) + 1));
    std::ifstream in(located.substr(0, end_of_file));
    std::string text;
    for (int k = 0; k < line; ++k) std::getline(in, text);
    return column >= 1 && static_cast<std::size_t>(column) <= text.size() &&
           text.compare(column - 1, value.size(), value) == 0;
  };
  CommandResult result = run({"viscosity", index, "--columns", "volume_fraction,rheology.eta_s"});
  EXPECT_EQ(result.code, 1);
  EXPECT_EQ(result.err, "thicket fit: " + index +
                            ":4:83: column 'volume_fraction' of point-0001: expected a volume fraction in (0, 1), got "
                            "'-0.52'\n");
  EXPECT_TRUE(points_at(result.err, "-0.52")) << result.err;
  write("p1.yaml", "rheology:\n  eta_s: {mean: 250, stderr: 1}\n");
  write("index.yaml", "keys: [volume_fraction]\npoints:\n"
                      "  - {name: point-0000, summary: p0.yaml, status: complete, set: {volume_fraction: 0.5}}\n"
                      "  - {name: point-0002, summary: p2.yaml, status: complete, set: {volume_fraction: 0.54}}\n");
  result = run({"viscosity", index, "--columns", "volume_fraction,rheology.eta_s"});
  EXPECT_EQ(result.err, "thicket fit: " + (directory_ / "p2.yaml").string() +
                            ":2:17: column 'rheology.eta_s' of point-0002: expected a number > 0, got '-560'\n");
  EXPECT_TRUE(points_at(result.err, "-560")) << result.err;
}

TEST_F(FitCommand, HelpListsTheKinds) {
  const CommandResult result = run({"--help"});
  EXPECT_EQ(result.code, 0);
  for (const char* kind : {"viscosity", "jamming-contacts", "jamming-relation", "contact-deficit", "force-distribution",
                           "frictional-fraction"}) {
    EXPECT_NE(result.out.find(kind), std::string::npos) << kind;
  }
}

}  // namespace
}  // namespace thicket::app
