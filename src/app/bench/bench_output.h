// `lancer bench` output: CSV rows, Markdown tables and SVG log-log plots of error against time.
#pragma once

#include "app/bench/bench_results.h"

#include <string>
#include <vector>

namespace lancer::app {

std::string bench_csv(const std::vector<SceneBench>& scenes);
std::string trace_csv(const std::vector<TraceRow>& rows);

/// One section per scene: measurements, then per strategy the fitted slope and time to target.
std::string bench_markdown(const std::vector<SceneBench>& scenes, double target_relmse, const std::string& plot_dir);
std::string trace_markdown(const std::vector<TraceRow>& rows);

/// relMSE against median seconds on log-log axes, one line per strategy, with the target level.
std::string bench_svg(const SceneBench& scene, double target_relmse);

}  // namespace lancer::app
