# omni3d_sim: the Embree ray tracer, scenes, ground truth, POV-Ray export (issue 3, 4).
