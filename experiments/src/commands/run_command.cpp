// `qshape run [CONFIG.toml] [--out DIR]`: the main job, the DSCC 2012 case study. Without
// a config it runs the built-in experiments/configs/paper.toml; plant.model = "ieej_benchmark"
// runs the IEEJ benchmark case (experiments/configs/ieej-benchmark.toml). Progress goes to stderr,
// the one-screen summary to stdout, results and figures to DIR (default results/paper).
#include <iostream>
#include <stdexcept>
#include <string>

#include "case_study/case_study.hpp"
#include "case_study/case_study_errors.hpp"
#include "case_study/ieej_case_study.hpp"
#include "commands/commands.hpp"
#include "config/case_study_config.hpp"

namespace qshape::cli {

void register_run_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand(
      "run", "Reproduce the DSCC 2012 case study (default: the built-in paper.toml)");
  auto config_path = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("results/paper");
  cmd->add_option("config", *config_path,
                  "Experiment config (TOML); keys not set keep the "
                  "values of experiments/configs/paper.toml");
  cmd->add_option("--out", *out_dir, "Output directory (created if needed)")->capture_default_str();
  cmd->callback([&context, config_path, out_dir]() {
    const experiments::CaseStudyConfig config =
        config_path->empty() ? experiments::default_case_study_config()
                             : experiments::load_case_study_config(*config_path);
    try {
      if (config.plant == experiments::PlantModel::ieej_benchmark) {
        const experiments::IeejCaseStudySummary summary = experiments::run_ieej_case_study(
            config, *out_dir, [](const experiments::CaseStudyProgress& p) {
              std::cerr << "[" << p.step << "/" << p.total_steps << "] " << p.message << "\n";
            });
        std::cout << experiments::ieej_summary_text(summary);
        std::cout << "Results in " << *out_dir
                  << "/ (summary.json, ieej_cases.csv, figures, CSV)\n";
        context.exit_code = ExitCode::success;
        return;
      }
      const experiments::CaseStudySummary summary = experiments::run_case_study(
          config, *out_dir, [](const experiments::CaseStudyProgress& p) {
            std::cerr << "[" << p.step << "/" << p.total_steps << "] " << p.message << "\n";
          });
      std::cout << experiments::summary_text(summary);
      std::cout << "Results in " << *out_dir << "/ (summary.json, figures, CSV)\n";
      context.exit_code = ExitCode::success;
    } catch (const experiments::CaseStudyNumericalError& e) {
      std::cerr << "qshape: numerical failure: " << e.what() << "\n";
      context.exit_code = ExitCode::numerical_failure;
    }
  });
}

}  // namespace qshape::cli
