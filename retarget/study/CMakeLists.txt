# The study tools behind the shipped parameters and `jodtune fit|stats|scale|evaluate|evaluate-local`:
# CSV tables, statistics, Levenberg–Marquardt, power-model and table fits, Thurstone scaling, metric
# evaluation against subjective scores. They never compute a metric: the caller passes the values.
jodtune_module(retarget_study DEPS jodtune_retarget jodtune_core Eigen3::Eigen nlohmann_json::nlohmann_json)
