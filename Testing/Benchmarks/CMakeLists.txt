# One executable per module's kernels, all run by Testing/Benchmarks/run.sh,
# which also runs the peers (in a venv) and prints the table with ratios.
add_executable(ArticulateBenchmarks
  BenchmarkCore.cxx)
target_link_libraries(ArticulateBenchmarks PRIVATE Articulate::Core benchmark::benchmark)

# The benchmark programs still run (smallest size, a few iterations): a check
# that they build and work, not a measurement.
add_test(NAME ArticulateBenchmarks-smoke
  COMMAND ArticulateBenchmarks --benchmark_min_time=0.001 --benchmark_filter=/1000$)

# Speech: a plain harness (accuracy and speed in one table), not Google Benchmark.
add_executable(ArticulateSpeechBenchmark BenchmarkSpeech.cxx)
target_link_libraries(ArticulateSpeechBenchmark PRIVATE Articulate::Speech Articulate::Core)

add_executable(ArticulateSimulationBenchmark BenchmarkSimulation.cxx)
target_link_libraries(ArticulateSimulationBenchmark PRIVATE Articulate::Simulation Articulate::Core VTK::IOXML)
