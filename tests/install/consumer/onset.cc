// onset CASE [SPEEDS...]: the Campbell onset of a case through the installed whirl package.
#include <whirl/whirl.h>

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: onset CASE [SPEED_HZ...]\n");
    return 2;
  }
  try {
    whirl::CampbellRequest request;
    for (int i = 2; i < argc; ++i) request.speeds_hz.push_back(std::stod(argv[i]));
    const whirl::CampbellDiagram diagram = whirl::campbell(whirl::load_case(argv[1]), request);
    if (!diagram.onset()) {
      std::printf("whirl %s: no onset\n", whirl::version().c_str());
      return 1;
    }
    std::printf("whirl %s: onset %.6g Hz, whirl at %.6g Hz\n", whirl::version().c_str(),
                diagram.onset()->speed_hz, diagram.onset()->frequency_hz);
    return 0;
  } catch (const whirl::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
