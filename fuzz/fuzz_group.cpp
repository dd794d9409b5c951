// libFuzzer target: `erlangen group`'s JSON reader and the completion it prints. The reader may
// refuse the input (an erlangen::Error); a group it accepted is completed and printed without
// any exception (io/group_json.hpp's contract), whatever its maps are.
#include "fuzz_support.hpp"

#include "erlangen/io/group_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace erlangen;
  PaperGroup group;
  if (!fuzz::accepted(
          [&] { group = paper_group_from_json({reinterpret_cast<const char*>(data), size}, "fuzz.json"); }))
    return 0;
  for (const std::string& w : group.warnings) fuzz::check_message(w);
  const std::string printed = completed_group_json(group, "fuzz.json").dump(2);
  if (printed.empty()) fuzz::finding("empty document", "");
  return 0;
}
