// seed_queries - starting inputs for the oracle_lines harness: one JSON line
// per file, from every claim's generator (so every op and its fields appear)
// plus malformed lines from ORACLE.md. Deterministic (fixed seeds).
//
//   fuzz_seed_queries OUTDIR [PER_CLAIM]
//
// tools/fuzz.sh seed oracle_lines writes them to the work corpus and merges
// the coverage-adding ones into corpus/fuzz/oracle_lines/.
#include "dexrot/claims/source.hpp"
#include "dexrot/claims/claims.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " OUTDIR [PER_CLAIM]\n";
    return 2;
  }
  std::filesystem::path dir(argv[1]);
  std::size_t per_claim = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2;
  std::filesystem::create_directories(dir);
  std::vector<std::string> lines = {
      R"({"op":"ops","id":1})",
      R"({"op":"motion","id":5,"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":0.2})",
      R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":[1,1],"Q":[1,0],"t":"1/5","backend":"cpp"})",
      R"({"op":"force_closure","contacts":[{"point":[0,0],"push":[1,0]},{"point":[1,0],"push":[-1,0]},{"point":[0,0],"push":[0,1]}]})",
      R"({"op":"force_closure","polygon":[[0,0],[2,0],[2,2],[0,2]],"contacts":[{"edge":3,"point":[0,"1/2"],"mu":"1/2"},{"edge":1,"point":[2,"3/2"],"mu":"0.6"}]})",
      R"({"op":"force_closure","contacts":[{"point":[0,0],"push":[0,0],"mu":"1"}]})",
      R"({"op":"force_closure","contacts":[{"point":[0,0],"push":[1,0],"mu":"-1/2"}]})",
      R"({"op":"critical_friction","polygon":[[0,0],[4,0],[1,3]],"contacts":[{"edge":0,"point":[1,0]},{"edge":1,"point":[3,1]},{"edge":2,"point":["1/3",1]}],"width":"1/1000"})",
      "not json\n\n{\"op\":\"ops\",\"id\":[2]}\r\n",
      R"({"op":"nope","id":{"a":null}})",
  };
  std::uint64_t seed = 1;
  for (const auto& c : dexrot::claims::all_claims())
    for (std::size_t n = 0; n < per_claim; ++n) {
      dexrot::claims::PrngSource src(seed++);
      lines.push_back(c.generate(src).dump());
    }
  for (const auto& l : lines) {
    std::string text = l.back() == '\n' ? l : l + "\n";
    char name[32];
    std::snprintf(name, sizeof name, "seed-%016llx", static_cast<unsigned long long>(dexrot::claims::fnv1a(text)));
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  std::cout << "wrote " << lines.size() << " seed queries to " << dir.string() << "\n";
  return 0;
}
