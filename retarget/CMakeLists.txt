# Metric value -> JOD mapping, its fitted parameters, and the statistics behind them.
jodtune_module(retarget DEPS jodtune_core Eigen3::Eigen)
