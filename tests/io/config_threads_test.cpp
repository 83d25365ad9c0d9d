// ConfigNode read from several threads at once, as the variants of a sweep read their params
// (copies of one document with overrides): every thread reads its own values, no key read by one
// thread is lost (to_json, which marks nothing, runs meanwhile), and a key nobody read is still
// the error. scripts/tsan.sh runs these under ThreadSanitizer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "omni3d/io/config.h"

namespace omni3d {
namespace {

constexpr int kKeys = 40;
constexpr int kVariants = 4;

// params: {k0: {value: 0, list: [0, 1, 2]}, ..., unread: 1}; variant v sets k0.value to 100 + v.
std::string document_text() {
  std::string text = "params:\n";
  for (int i = 0; i < kKeys; ++i) {
    text += "  k" + std::to_string(i) + ": {value: " + std::to_string(i) + ", list: [" +
            std::to_string(i) + ", 1, 2]}\n";
  }
  text += "  unread: 1\nvariants: [100, 101, 102, 103]\n";
  return text;
}

constexpr int kSlice = kKeys / kVariants;

// The sum of the values that variant v reads in its slice of the keys, k[v * kSlice] on.
double read_slice(const ConfigNode& params, int v) {
  double sum = 0;
  for (int i = v * kSlice; i < (v + 1) * kSlice; ++i) {
    const ConfigNode entry = params.at("k" + std::to_string(i));
    sum += entry.at("value").as_double() + entry.get_or<double>("missing", 0.0);
    for (const double x : entry.at("list").as_doubles(3)) sum += x;
  }
  return sum;
}

// What read_slice gives when every value is as written (and variant v's k0.value is 100 + v).
double expected_slice_sum(int v) {
  double sum = 0;
  for (int i = v * kSlice; i < (v + 1) * kSlice; ++i) sum += (i == 0 ? 100 + v : i) + (i + 3);
  return sum;
}

// Each thread reads its slice of the keys once, half way through writing its variant's JSON over
// and over (as a sweep's variants read their params while others record theirs): a read that
// another thread's to_json dropped would be an unknown key below.
TEST(ConfigThreads, VariantsReadTheirOwnValuesAndNoReadIsLost) {
  const ConfigNode root = ConfigNode::parse(document_text(), "doc.yaml");
  const ConfigNode params = root.at("params");
  const std::vector<ConfigNode> values = root.at("variants").items();
  std::vector<ConfigNode> variants;
  for (int v = 0; v < kVariants; ++v) {
    variants.push_back(params.with_overrides({{"k0.value", values[v]}}));
  }
  std::vector<double> sums(kVariants);
  std::vector<nlohmann::json> written(kVariants);
  std::vector<std::thread> threads;
  for (int v = 0; v < kVariants; ++v) {
    threads.emplace_back([&, v] {
      for (int round = 0; round < 40; ++round) {
        written[v] = variants[v].to_json();
        if (round == 20) sums[v] = read_slice(variants[v], v);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int v = 0; v < kVariants; ++v) {
    EXPECT_EQ(sums[v], expected_slice_sum(v)) << v;
    EXPECT_EQ(written[v]["k0"]["value"], std::to_string(100 + v)) << v;
    EXPECT_EQ(written[v]["k39"]["list"][0], "39") << v;
  }
  try {
    params.check_all_used();
    FAIL() << "'unread' was never read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "params.unread") << e.what();
    EXPECT_EQ(e.line(), kKeys + 2) << e.what();
  }
}

TEST(ConfigThreads, ToJsonMarksNothing) {
  const ConfigNode root = ConfigNode::parse("a: {b: [1, {c: 2}]}\nd: 3\n", "doc.yaml");
  const nlohmann::json all = root.to_json();
  EXPECT_EQ(all["a"]["b"][1]["c"], "2");
  EXPECT_EQ(all["d"], "3");
  try {
    root.check_all_used();
    FAIL() << "to_json marked keys as read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "a") << e.what();
  }
}

}  // namespace
}  // namespace omni3d
