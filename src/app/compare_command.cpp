// `lancer compare TEST REFERENCE`: error figures and a pass/fail verdict between two images.
#include "app/commands.h"
#include "app/compare_options.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"

#include <future>
#include <memory>

namespace lancer::app {

Command add_compare_command(CLI::App& app) {
  struct Args {
    std::string test, reference;
    CompareArgs compare;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare an image against a reference (exit 0 within thresholds, 1 not)");
  cmd->add_option("test", args->test, "Image to check (any format OpenImageIO reads)")->required();
  cmd->add_option("reference", args->reference, "Reference image")->required();
  add_compare_options(cmd, args->compare);
  return [args] {
    if (!args->compare.diff.empty()) check_output_path(args->compare.diff);  // before the work, like every output
    // the two files are decoded side by side (each decode is itself threaded by OpenEXR)
    auto reference_read = std::async(std::launch::async, [&] { return read_image(args->reference); });
    const Image test = read_image(args->test);
    const Image reference = reference_read.get();
    return run_comparison(test, args->test, reference, args->reference, args->compare);
  };
}

}  // namespace lancer::app
