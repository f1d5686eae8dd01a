// libFuzzer target: the campaign config loader (experiments/app/campaign.hpp) on a config file's
// text, as `ritstar bench --config FILE` reads it, with and without --quick. The seeds are the
// shipped configs (experiments/configs/).
#include "experiments/app/campaign.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ritstar::fuzz::input_text(data, size);
  for (const bool quick : {false, true})
    ritstar::fuzz::expect_only_input_errors(
        [&] { const auto spec = ritstar::parse_campaign_config(text, "fuzz-input.yaml", quick); });
  return 0;
}
