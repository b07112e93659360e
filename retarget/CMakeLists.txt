# Metric value -> JOD mapping (viewing geometry, model, shipped parameters): what the tuner scores
# with. The fitting and statistics that produce the parameters are in study/.
jodtune_module(retarget DEPS jodtune_core)
