// libFuzzer target: the scenario reader (app/scenario/scenario_reader.h) on arbitrary bytes.
// A crash, a sanitizer report or an exception other than ScenarioError is a finding. Every text
// the reader accepts must also survive the writer: formatScenario() of it must read back
// without an error (scenario_writer.h promises the round trip). How to run: docs/reliability.md.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/scenario/scenario_error.h"
#include "app/scenario/scenario_reader.h"
#include "app/scenario/scenario_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  spine::Scenario s;
  try {
    s = spine::parseScenario(text, "fuzz.xml");
  } catch (const spine::ScenarioError&) {
    return 0;   // refused with a message: the expected outcome for most inputs
  }
  const std::string again = spine::formatScenario(s);
  try {
    spine::parseScenario(again, "fuzz-roundtrip.xml");
  } catch (const spine::ScenarioError& e) {
    std::fprintf(stderr, "accepted scenario does not read back after formatScenario: %s\n%s\n", e.what(), again.c_str());
    std::abort();
  }
  return 0;
}
