// omni3d: the command line. Thin: parses flags and calls the libraries.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.h"
#include "omni3d/capture/v4l2_device.h"
#include "omni3d/io/error.h"
#include "omni3d/runner/run.h"

int main(int argc, char** argv) {
  CLI::App app{"omni3d: simulation and evaluation of omnidirectional stereo sensors"};
  app.require_subcommand(1);
  omni3d::apps::add_run_command(app);
  omni3d::apps::add_render_command(app);
  omni3d::apps::add_epipolar_command(app);
  omni3d::apps::add_export_pov_command(app);
  omni3d::apps::add_compare_renderers_command(app);
  omni3d::apps::add_calibrate_command(app);
  omni3d::apps::add_stereo_calibrate_command(app);
  omni3d::apps::add_capture_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const omni3d::InputError& e) {
    std::cerr << "omni3d: error: " << e.what() << "\n";
    return 2;
  } catch (const omni3d::ChecksFailed& e) {
    std::cerr << "omni3d: checks failed: " << e.what() << "\n";
    return 4;
  } catch (const omni3d::capture::DeviceError& e) {
    std::cerr << "omni3d: device error: " << e.what() << "\n";
    return 5;
  } catch (const omni3d::EstimationError& e) {
    std::cerr << "omni3d: estimation failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "omni3d: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
