#include "cli/analysis_options.hpp"

#include <any>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "text/json_text.hpp"

namespace mocapkf::cli {

namespace {

template <class T>
std::string default_text(const T& value) {
  return text::json_text(nlohmann::json(value));
}
template <class T>
std::string default_text(const std::optional<T>&) {
  return "";
}

// One command-line option per flag; every method field that shares the flag receives its value.
struct FlagBinder {
  CLI::App* cmd;
  struct Bound {
    CLI::Option* option = nullptr;
    std::string methods;  // "amplitude, saliency": whose setting it is
    std::string help;
    std::any targets;  // std::shared_ptr<std::vector<T*>>
  };
  std::map<std::string, Bound, std::less<>> bound;

  template <class T>
  void bind(const keyframes::MethodInfo& method, const keyframes::Field<T>& field) {
    using Targets = std::vector<T*>;
    auto [it, fresh] = bound.try_emplace(std::string(field.flag));
    if (fresh) {
      auto targets = std::make_shared<Targets>();
      it->second.targets = targets;
      it->second.option = cmd->add_option_function<T>(
          "--" + std::string(field.flag),
          [targets](const T& v) {
            for (T* t : *targets) *t = v;
          },
          "");
      it->second.help = std::string(field.help);
      if (const std::string d = default_text(field.value); !d.empty()) it->second.option->default_str(d);
    }
    Bound& b = it->second;
    b.methods += (b.methods.empty() ? "" : ", ") + std::string(method.id);
    b.option->description(b.methods + ": " + b.help);
    auto* targets = std::any_cast<std::shared_ptr<Targets>>(&it->second.targets);
    if (!targets) throw std::logic_error("--" + std::string(field.flag) + " names settings of different types");
    (*targets)->push_back(&field.value);
  }
};

// "budget and budget-exact cubic, the others linear": the methods whose own differs from linear.
std::string own_interpolations() {
  std::string cubic;
  for (const keyframes::MethodInfo& m : keyframes::method_infos())
    if (m.interpolation != eval::Interpolation::Linear)
      cubic += (cubic.empty() ? "" : " and ") + std::string(m.id) + " " + std::string(eval::to_string(m.interpolation));
  return cubic.empty() ? "linear" : cubic + ", the others linear";
}

}  // namespace

void add_read_limit_options(CLI::App* cmd, io::ReadLimits& limits) {
  const std::string group = "Read limits";
  cmd->add_option_function<std::uint64_t>(
         "--max-file-mb", [&limits](std::uint64_t mb) { limits.max_file_bytes = mb << 20; },
         "Largest motion file read, MiB (default " + std::to_string(limits.max_file_bytes >> 20) + ")")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 20))
      ->group(group);
  cmd->add_option("--max-joints", limits.max_joints, "Most joints (End Sites included) a file may declare")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-channels", limits.max_channels, "Most channels a file may declare")
      ->check(CLI::Range(1, 1 << 26))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-name-bytes", limits.max_name_bytes, "Longest joint or bone name, bytes")
      ->check(CLI::Range(1, 1 << 24))
      ->capture_default_str()
      ->group(group);
  cmd->add_option("--max-joint-frames", limits.max_joint_frames,
                  "Most frames × joints per clip (24 bytes each once FK ran)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str()
      ->group(group);
}

void add_analysis_options(CLI::App* cmd, AnalysisCli& cli) {
  add_read_limit_options(cmd, cli.limits);
  cmd->add_option("--k", cli.options.params.k, "Exactly this many key frames (default: the amplitude method's own K)")
      ->check(CLI::Range(2, 1 << 30));
  cmd->add_option("--interp", cli.interp,
                  "Reconstruction of every method: linear (unwrapped), slerp, raw (the stored values as they are, no "
                  "unwrapping), or cubic (Hermite curves with fitted tangents, docs/animation.md)")
      ->check(CLI::IsMember({"linear", "slerp", "raw", "cubic"}))
      ->default_str("each method's own: " + own_interpolations());
  FlagBinder binder{cmd, {}};
  keyframes::for_each_field(cli.options.params, [&](const keyframes::MethodInfo& method, auto field) {
    if (!field.flag.empty()) binder.bind(method, field);
  });
  cmd->add_option("--lowess-span", cli.options.curve.lowess_span_fraction, "Lowess span as a share of the clip")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_flag("--keep-tpose", cli.options.keep_tpose,
                "Analyse an inserted T-pose frame 0 too (cgspeed CMU conversions; left out by default)");
}

void finish_analysis_options(AnalysisCli& cli, const std::vector<std::string>& methods) {
  if (cli.interp) {
    eval::Interpolation interpolation{};
    if (!eval::parse_interpolation(*cli.interp, interpolation))
      throw CLI::ValidationError("--interp", "must be linear, slerp, raw or cubic");
    cli.options.params.interpolation = interpolation;
  }
  if (methods.empty()) throw CLI::ValidationError("name at least one key-frame method");
  try {
    keyframes::validate_settings(cli.options.params);
    for (const std::string& m : methods) keyframes::check_runnable(m, cli.options.params);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(e.what());
  }
  cli.options.methods = methods;
}

CLI::Validator method_check(bool list) {
  return CLI::Validator(
      [list](std::string& text) -> std::string {
        try {
          for (const std::string& m : list ? split_methods(text) : std::vector<std::string>{text})
            keyframes::find_method(m);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return {};
      },
      list ? "METHOD[,METHOD...]" : "METHOD");
}

std::string method_help(const std::string& what) {
  std::string text = what + ":";
  for (const keyframes::MethodInfo& m : keyframes::method_infos())
    text += "\n  " + std::string(m.id) + " — " + std::string(m.summary);
  return text;
}

std::vector<std::string> split_methods(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string m; std::getline(in, m, ',');)
    if (!m.empty()) out.push_back(m);
  return out;
}

nlohmann::json json_number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace mocapkf::cli
