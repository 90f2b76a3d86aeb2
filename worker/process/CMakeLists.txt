# shepherd_worker_lib: the worker process's loop (connect, hello, demand, evaluation threads,
# heartbeats, reconnect) and the synthetic evaluator of --zero-cost.
shepherd_library(shepherd_worker_lib
  SOURCES src/worker.cc src/evaluation_queue.cc src/simulate.cc src/synthetic.cc
  PUBLIC_LIBS shepherd_proto shepherd_common shepherd_job shepherd_wire shepherd_curve shepherd_eval
              cppzmq Threads::Threads
              absl::status absl::statusor absl::strings spdlog::spdlog CLI11::CLI11)
