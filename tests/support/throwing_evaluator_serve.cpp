// `shelter_throwing_serve`: the real server (StudyService + ApiServer over a real store) with
// every optimisation's simulation evaluator wrapped in ThrowingEvaluatorDouble, a test double
// that forwards the first evaluation of each run to the solver and throws at the second. It
// stands in for an evaluation that throws, for the tests of "errors are data".
// Usage: shelter_throwing_serve serve --db FILE --port 0 [--workers N] [--token-file F]
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "api_server.h"
#include "study_service.h"

namespace {

/// Test double: the real evaluator until evaluation `throw_at`, which throws.
class ThrowingEvaluatorDouble : public shelter::DesignEvaluator {
 public:
  ThrowingEvaluatorDouble(shelter::DesignEvaluator& real, int throw_at)
      : real_(real), throw_at_(throw_at) {}
  std::map<std::string, double> design_metrics(const nlohmann::json& p) override {
    return real_.design_metrics(p);
  }
  shelter::Evaluation evaluate(const shelter::EvaluationRequest& r) override {
    const int call = ++calls_;  // the loop may evaluate side by side
    if (call == throw_at_)
      throw std::runtime_error("ThrowingEvaluatorDouble: evaluation " + std::to_string(call) +
                               " throws by design");
    return real_.evaluate(r);
  }
  void judged(const shelter::Evaluation& e) override { real_.judged(e); }

 private:
  shelter::DesignEvaluator& real_;
  int throw_at_;
  std::atomic<int> calls_{0};
};

std::string token_of(const std::string& file) {
  std::ifstream in(file);
  std::string t;
  in >> t;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  shelter::ServerConfig c;
  c.scenes_dir = SHELTER_SCENES_DIR;
  c.web_dir = SHELTER_SOURCE_WEB_DIR;
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--db") c.db = value;
    if (flag == "--port") c.port = std::stoi(value);
    if (flag == "--workers") c.workers = std::stoi(value);
    if (flag == "--lease-s") c.lease.lease_s = std::stod(value);
    if (flag == "--token-file") c.token = token_of(value);
  }
  c.wrap_evaluator = [](shelter::DesignEvaluator& real) {
    return std::make_unique<ThrowingEvaluatorDouble>(real, 2);
  };
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  try {
    shelter::StudyService service(c);
    shelter::ApiServer api(service);
    const int port = api.start();
    std::printf(
        "shelter serve: listening on http://%s:%d (test double ThrowingEvaluatorDouble, "
        "%d studies resumed)\n",
        c.host.c_str(), port, service.resumed());
    std::fflush(stdout);
    int sig = 0;
    sigwait(&stop, &sig);
    api.stop();
    service.stop(5);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
