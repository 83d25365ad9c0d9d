# omni3d_reports: report writers and the paper's reference values.
