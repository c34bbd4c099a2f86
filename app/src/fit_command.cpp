#include "thicket/app/fit_command.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>

#include "thicket/analysis/csv_table.hpp"
#include "thicket/analysis/errors.hpp"
#include "thicket/app/command_line.hpp"
#include "thicket/app/sweep_table.hpp"
#include "thicket/analysis/paper_fits.hpp"

namespace thicket::app {
namespace po = boost::program_options;
namespace {

// The command line's exit codes (command_line.hpp): a mistake in the options or the data is bad
// input; a fit that cannot be made from data that read well is the fit's failure.
constexpr int fit_exit_ok = exit_ok;
constexpr int fit_exit_bad_input = exit_bad_input;
constexpr int fit_exit_failed = exit_run_failed;

// A mistake on the command line (as opposed to in the data).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FitKind {
  const char* name;
  const char* columns;  // default X,Y,ERR column names
  const char* summary;
};

constexpr FitKind fit_kinds[] = {
    {"viscosity", "phi,eta_s,err", "Eq. 1: eta_s = alpha (phi_J - phi)^p, p = -2 or --exponent free; prints phi_J, alpha, p"},
    {"jamming-contacts", "phi,Z,err", "Z linear over phi_J - phi <= --window (0.011), at --phi-j; prints Z_J, slope"},
    {"jamming-relation", "phi_J,Z_J,err", "Eq. 2: phi_J = Z_J / (Z_J + 2 q); prints q"},
    {"contact-deficit", "delta_phi,delta_Z,err", "delta_Z = prefactor delta_phi^n; prints n, prefactor"},
    {"force-distribution", "theta,pdf,err", "Eq. 3: P = a (1 - b exp(-c theta^2)) exp(-beta theta); prints a, b, c, beta"},
    {"frictional-fraction", "sigma,f,err",
     "Eq. 4: f = int_{alpha sigma*/sigma}^inf P / int_0^inf P, P from --a --b --c --beta; prints alpha"},
};

std::string usage_text() {
  std::ostringstream text;
  text << "usage: thicket fit KIND DATA.csv|SWEEP_OUTPUT/index.yaml [options]\n"
          "  (a sweep index is read as a table of its complete points: the numeric grid keys and every\n"
          "   summary figure, means as rheology.eta_s with rheology.eta_s.stderr; docs/sweeps.md)\n\n"
          "kinds (default columns X,Y[,ERR]):\n";
  for (const FitKind& kind : fit_kinds) text << "  " << kind.name << " (" << kind.columns << ")\n      " << kind.summary << "\n";
  return text.str();
}

const FitKind& find_kind(const std::string& name) {
  for (const FitKind& kind : fit_kinds) {
    if (name == kind.name) return kind;
  }
  std::string names;
  for (const FitKind& kind : fit_kinds) names += (names.empty() ? "" : ", ") + std::string(kind.name);
  throw UsageError("unknown fit kind '" + name + "' (kinds: " + names + ")");
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) names.push_back(name);
  return names;
}

// The X, Y and (if any) ERR columns of the table. With the default names the ERR column is used if
// the file has it; with --columns X,Y only the two, with --columns X,Y,ERR all three must exist.
struct Columns {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> error;
};
// What a column's values must be for the fit to mean anything; a value outside is refused
// naming its row (a negative density or volume fraction would otherwise be fitted).
enum class Values { any, positive, non_negative, volume_fraction };

std::vector<double> read_values(const analysis::CsvTable& table, const std::string& name, Values values) {
  switch (values) {
    case Values::positive: return table.positive_numbers(name);
    case Values::non_negative: return table.non_negative_numbers(name);
    case Values::volume_fraction: return table.volume_fractions(name);
    case Values::any: break;
  }
  return table.numbers(name);
}

Columns read_columns(const analysis::CsvTable& table, const std::vector<std::string>& names, bool error_required,
                     Values x_values, Values y_values) {
  Columns columns;
  columns.x = read_values(table, names[0], x_values);
  columns.y = read_values(table, names[1], y_values);
  if (names.size() > 2 && (error_required || table.has_column(names[2]))) columns.error = table.positive_numbers(names[2]);
  return columns;
}

struct FitOptions {
  std::string columns;
  std::string exponent = "-2";
  std::optional<double> phi_J;
  double phi_J_stderr = 0.0;
  double window = 0.011;
  double min_delta_phi = 0.0;
  double max_delta_phi = std::numeric_limits<double>::infinity();
  bool pure_exponential = false;
  bool dip = false;
  double a = 1.0;
  double b = 0.0;
  std::optional<double> c;
  std::optional<double> beta;
  std::optional<double> sigma_star;
};

double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw UsageError(option + " expects a number or 'free', got '" + text + "'");
  return value;
}

void emit_value(YAML::Emitter& yaml, const std::string& name, const analysis::FittedValue& value) {
  yaml << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap;
  yaml << YAML::Key << "value" << YAML::Value << value.value;
  if (value.fixed) {
    yaml << YAML::Key << "fixed" << YAML::Value << true;
  } else {
    yaml << YAML::Key << "stderr" << YAML::Value << value.standard_error;
  }
  yaml << YAML::EndMap;
}

void emit_quality(YAML::Emitter& yaml, const analysis::FitQuality& quality) {
  yaml << YAML::Key << "chi2" << YAML::Value << quality.chi2;
  yaml << YAML::Key << "dof" << YAML::Value << quality.dof;
  // "given": weighted by the ERR column; "scatter": unweighted, errors scaled by chi2/dof.
  yaml << YAML::Key << "errors" << YAML::Value << (quality.errors_given ? "given" : "scatter");
}

void run_fit(const FitKind& kind, const analysis::CsvTable& table, const std::vector<std::string>& columns,
             bool error_required, const FitOptions& options, YAML::Emitter& yaml) {
  const std::string name = kind.name;
  if (name == "viscosity") {
    analysis::ViscosityFitOptions fit_options;
    if (options.exponent == "free") {
      fit_options.fixed_exponent = std::nullopt;
    } else {
      fit_options.fixed_exponent = parse_number(options.exponent, "--exponent");
      if (!(*fit_options.fixed_exponent < 0.0)) throw UsageError("--exponent must be < 0 (a divergence), got " + options.exponent);
    }
    const Columns data = read_columns(table, columns, error_required, Values::volume_fraction, Values::positive);
    const analysis::ViscosityFit fit = analysis::fit_viscosity(data.x, data.y, data.error, fit_options);
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    emit_value(yaml, "phi_J", fit.phi_J);
    emit_value(yaml, "alpha", fit.alpha);
    emit_value(yaml, "p", fit.exponent);
    emit_quality(yaml, fit.quality);
  } else if (name == "jamming-contacts") {
    if (!options.phi_J) throw UsageError("jamming-contacts needs --phi-j (from `thicket fit viscosity`)");
    if (!(options.window > 0.0)) throw UsageError("--window must be > 0");
    if (!(options.phi_J_stderr >= 0.0)) throw UsageError("--phi-j-stderr must be >= 0");
    const Columns data = read_columns(table, columns, error_required, Values::volume_fraction, Values::any);
    const analysis::JammingContactsFit fit =
        analysis::fit_jamming_contacts(data.x, data.y, data.error, {*options.phi_J, options.phi_J_stderr, options.window});
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    yaml << YAML::Key << "window" << YAML::Value << options.window;
    emit_value(yaml, "phi_J", {*options.phi_J, options.phi_J_stderr, options.phi_J_stderr == 0.0});
    emit_value(yaml, "Z_J", fit.Z_J);
    emit_value(yaml, "slope", fit.slope);
    emit_quality(yaml, fit.quality);
  } else if (name == "jamming-relation") {
    const Columns data = read_columns(table, columns, error_required, Values::volume_fraction, Values::positive);
    const analysis::JammingRelationFit fit = analysis::fit_jamming_relation(data.x, data.y, data.error);
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    emit_value(yaml, "q", fit.q);
    emit_quality(yaml, fit.quality);
  } else if (name == "contact-deficit") {
    if (!(options.min_delta_phi <= options.max_delta_phi)) throw UsageError("--min-delta-phi is above --max-delta-phi");
    const Columns data = read_columns(table, columns, error_required, Values::positive, Values::any);
    const analysis::ContactDeficitFit fit =
        analysis::fit_contact_deficit(data.x, data.y, data.error, {options.min_delta_phi, options.max_delta_phi});
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    emit_value(yaml, "n", fit.n);
    emit_value(yaml, "prefactor", fit.prefactor);
    emit_quality(yaml, fit.quality);
  } else if (name == "force-distribution") {
    if (options.dip && options.pure_exponential) throw UsageError("--dip and --pure-exponential exclude each other");
    const Columns data = read_columns(table, columns, error_required, Values::non_negative, Values::non_negative);
    const analysis::ForceDistributionFit fit =
        analysis::fit_force_distribution(data.x, data.y, data.error, {options.pure_exponential, options.dip});
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    emit_value(yaml, "a", fit.a);
    emit_value(yaml, "b", fit.b);
    if (!options.pure_exponential && !fit.at_bound) emit_value(yaml, "c", fit.c);
    emit_value(yaml, "beta", fit.beta);
    if (options.dip) yaml << YAML::Key << "at_bound" << YAML::Value << fit.at_bound;
    emit_quality(yaml, fit.quality);
  } else {  // frictional-fraction
    if (!options.beta || !options.sigma_star) throw UsageError("frictional-fraction needs --beta and --sigma-star (and --b, --c for Eq. 3's hole)");
    if (options.b != 0.0 && !options.c) throw UsageError("frictional-fraction needs --c when --b is not 0");
    const analysis::ForceDistributionParameters distribution{options.a, options.b, options.c.value_or(1.0), *options.beta};
    try {
      analysis::check_integrable(distribution);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
    if (!(*options.sigma_star > 0.0)) throw UsageError("--sigma-star must be > 0");
    const Columns data = read_columns(table, columns, error_required, Values::positive, Values::any);
    const analysis::FrictionalFractionFit fit =
        analysis::fit_frictional_fraction(data.x, data.y, data.error, {distribution, *options.sigma_star});
    yaml << YAML::Key << "rows" << YAML::Value << fit.quality.rows;
    yaml << YAML::Key << "sigma_star" << YAML::Value << *options.sigma_star;
    emit_value(yaml, "alpha", fit.alpha);
    emit_quality(yaml, fit.quality);
  }
}

int fit(const std::vector<std::string>& arguments, std::ostream& out) {
  po::options_description options("thicket fit options");
  FitOptions o;
  options.add_options()("help,h", "show this help")(
      "columns", po::value(&o.columns), "column names X,Y[,ERR] (default per kind, ERR used if present)")(
      "exponent", po::value(&o.exponent), "viscosity: p fixed at this value (default -2), or 'free' to fit it")(
      "phi-j", po::value<double>(), "jamming-contacts: phi_J to extrapolate Z to")(
      "phi-j-stderr", po::value(&o.phi_J_stderr), "jamming-contacts: stderr of phi_J, carried into Z_J's")(
      "window", po::value(&o.window), "jamming-contacts: use rows with phi_J - phi <= this (default 0.011)")(
      "min-delta-phi", po::value(&o.min_delta_phi), "contact-deficit: use rows with delta_phi >= this")(
      "max-delta-phi", po::value(&o.max_delta_phi), "contact-deficit: use rows with delta_phi <= this")(
      "pure-exponential", po::bool_switch(&o.pure_exponential), "force-distribution: hold b = 0 (high-mu limit)")(
      "dip", po::bool_switch(&o.dip),
      "force-distribution: keep 0 <= b <= 1 (a dip, as in Table 1); a minimum at b < 0 gives b = 0 (at_bound: true)")(
      "a", po::value(&o.a), "frictional-fraction: Eq. 3's a (cancels in Eq. 4; default 1)")(
      "b", po::value(&o.b), "frictional-fraction: Eq. 3's b (default 0)")(
      "c", po::value<double>(), "frictional-fraction: Eq. 3's c (needed when b != 0)")(
      "beta", po::value<double>(), "frictional-fraction: Eq. 3's beta")(
      "sigma-star", po::value<double>(), "frictional-fraction: the onset stress sigma* = F_CLM / (1.5 pi d^2)");
  std::string kind_name;
  std::string file;
  po::options_description hidden;
  hidden.add_options()("kind", po::value(&kind_name))("file", po::value(&file));
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description order;
  order.add("kind", 1).add("file", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(arguments).options(all).positional(order).run(), vm);
  po::notify(vm);
  if (vm.count("help") != 0u) {
    out << usage_text() << "\n" << options << "\n";
    return fit_exit_ok;
  }
  auto optional_number = [&vm](const char* key) -> std::optional<double> {
    if (vm.count(key) == 0u) return std::nullopt;
    return vm[key].as<double>();
  };
  o.phi_J = optional_number("phi-j");
  o.c = optional_number("c");
  o.beta = optional_number("beta");
  o.sigma_star = optional_number("sigma-star");

  if (kind_name.empty()) throw UsageError("missing KIND (see thicket fit --help)");
  const FitKind& kind = find_kind(kind_name);
  if (file.empty()) throw UsageError("missing DATA.csv");
  const bool columns_given = !o.columns.empty();
  const std::vector<std::string> columns = split_names(columns_given ? o.columns : kind.columns);
  if (columns.size() < 2 || columns.size() > 3 ||
      std::any_of(columns.begin(), columns.end(), [](const std::string& c) { return c.empty(); })) {
    throw UsageError("--columns expects X,Y or X,Y,ERR, got '" + o.columns + "'");
  }

  // A sweep's index.yaml is read as the table of its complete points (sweep_table.hpp).
  const bool sweep_index = file.size() > 5 && file.compare(file.size() - 5, 5, ".yaml") == 0;
  const analysis::CsvTable table = sweep_index ? sweep_table(file) : analysis::CsvTable::read_file(file);
  YAML::Emitter yaml;
  yaml.SetDoublePrecision(10);
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "fit" << YAML::Value << kind.name;
  yaml << YAML::Key << "file" << YAML::Value << file;
  run_fit(kind, table, columns, columns_given, o, yaml);
  yaml << YAML::EndMap;
  out << yaml.c_str() << "\n";
  return fit_exit_ok;
}

}  // namespace

int fit_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  try {
    return fit(arguments, out);
  } catch (const UsageError& error) {
    err << "thicket fit: " << error.what() << "\n";
    return fit_exit_bad_input;
  } catch (const po::error& error) {
    err << "thicket fit: " << error.what() << " (see thicket fit --help)\n";
    return fit_exit_bad_input;
  } catch (const analysis::FitError& error) {
    // Too few rows, no convergence, a parameter the data do not determine: the reason.
    err << "thicket fit: " << error.what() << "\n";
    return fit_exit_failed;
  } catch (const std::exception& error) {
    // DataError (names file, line, column), invalid_argument (the data break a fit's
    // precondition, e.g. eta_s <= 0).
    err << "thicket fit: " << error.what() << "\n";
    return fit_exit_bad_input;
  }
}

}  // namespace thicket::app
