#include <sstream>
#include <stdexcept>

#include "app/cli/commands.h"

namespace spine::cli {

std::string usage() {
  return "usage:\n"
         "  spinesim run SCENARIO.xml [--out DIR] [--variant V] [--data DIR] [--quiet]\n"
         "  spinesim compare SCENARIO.xml [--out DIR] [--jobs N] [--no-report] [--data DIR]\n"
         "  spinesim info SCENARIO.xml [--json] [--data DIR] [--muscles | --ligaments | --coordinates]\n"
         "  spinesim bench SCENARIO.xml [--integrators cvode,cpodes,rk-merson,rk3,semi-explicit-euler2] [--time T]\n"
         "  spinesim view RUN_DIR [--out FILE.html]   (3-D viewer page; default RUN_DIR/view.html)\n"
         "disc variants V: nonlinear, linear-GM, linear-H, linear-M\n";
}

Options parseArguments(int argc, char** argv) {
  Options o;
  o.self = argv[0];
  if (argc < 2) throw std::invalid_argument("missing command");
  o.command = argv[1];
  if (o.command == "-h" || o.command == "--help" || o.command == "help") {
    o.command = "help";
    return o;
  }
  if (o.command != "run" && o.command != "compare" && o.command != "info" && o.command != "bench" &&
      o.command != "view")
    throw std::invalid_argument("unknown command '" + o.command + "'; expected run, compare, info or bench");
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out") o.out_dir = value(i);
    else if (a == "--data") o.data_dir = value(i);
    else if (a == "--variant") o.variant = value(i);
    else if (a == "--jobs") o.jobs = std::stoi(value(i));
    else if (a == "--time") o.bench_time = std::stod(value(i));
    else if (a == "--json") o.json = true;
    else if (a == "--muscles" || a == "--ligaments" || a == "--coordinates") o.info_list = a.substr(2);
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--no-report") o.report = false;
    else if (a == "--integrators") {
      std::stringstream ss(value(i));
      std::string item;
      while (std::getline(ss, item, ',')) o.integrators.push_back(item);
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option '" + a + "'");
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw std::invalid_argument("unexpected argument '" + a + "'");
    }
  }
  if (o.scenario.empty())
    throw std::invalid_argument(o.command + (o.command == "view" ? " needs a run folder" : " needs a scenario file"));
  if (o.jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
  return o;
}

}  // namespace spine::cli
