// The physical calibration's text: one line, the full listing and the YAML file.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "omni3d/calib/physical_calibration.h"

namespace omni3d {
using namespace physical;

std::string PhysicalCalibrationReport::brief() const {
  char text[200];
  std::snprintf(text, sizeof(text), "physical model: rms %.4f px (unified %.4f px), %zu views, ",
                rms_px, unified.rms_px, views.size());
  return text + verdict;
}

std::string PhysicalCalibrationReport::full() const {
  std::ostringstream out;
  out << brief() << "\n";
  char line[160];
  for (int i = 0; i < kParams; ++i) {
    std::snprintf(line, sizeof(line), "  %-9s %.10g", names()[i], camera.params()[i]);
    const bool gauge = scale_held && i == kA;
    out << line
        << (gauge      ? std::string("  (held: no rim circle, the mirror's scale)")
            : fixed[i] ? std::string("  (held)")
                       : "  std " + std::to_string(std_dev[i]))
        << "\n";
  }
  if (!covariance_ok) out << "  std: " << covariance_message << "\n";
  for (const ModelFit* fit : {&unified, &physical}) {
    std::snprintf(line, sizeof(line), "  %-8s rms %.5f px, %d parameters, BIC %.1f, AIC %.1f\n",
                  fit->model.c_str(), fit->rms_px, fit->parameters, fit->bic, fit->aic);
    out << line;
  }
  for (const ViewResult& view : views) {
    std::snprintf(line, sizeof(line), "  view %s rms %.4f px\n", view.name.c_str(), view.rms_px);
    out << line;
  }
  return out.str();
}

}  // namespace omni3d
