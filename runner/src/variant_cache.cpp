#include "variant_cache.h"

#include <cstdio>

#include "omni3d/io/error.h"
#include "omni3d/io/json_file.h"
#include "omni3d/runner/run.h"

namespace omni3d {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

json VariantCache::key(const std::string& scenario, const StageSpec& spec,
                       const SweepVariant& variant, std::uint64_t seed) {
  json key = {{"scenario", scenario},   {"stage", spec.name}, {"type", spec.type},
              {"label", variant.label}, {"seed", seed},       {"params", variant.params.to_json()}};
  key["hash"] = fnv1a_hex(key.dump());
  return key;
}

bool VariantCache::has(const std::string& scenario, const std::string& stage,
                       const std::string& label, const json& key) const {
  const fs::path dir = folder(scenario, stage, label);
  if (!fs::exists(dir / "result.json")) return false;
  const fs::path key_file = dir / "key.json";
  const json stored = read_json_file(key_file);
  if (stored == key) return true;
  if (!stored.is_object()) throw InputError(key_file.string(), 0, "", "not a variant cache key");
  for (const char* field : {"scenario", "stage", "type", "label", "seed", "params"}) {
    if (stored.value(field, json()) == key[field]) continue;
    throw InputError(key_file.string(), 0, field,
                     "this cached variant was run with another " + std::string(field) + " (" +
                         stored.value(field, json()).dump() + ", this run has " +
                         key[field].dump() + "); remove " + dir.string() +
                         " or give another --variant-cache");
  }
  throw InputError(key_file.string(), 0, "hash", "differs from this run's variant");
}

VariantCache::Entry::Entry(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder.parent_path(), ec);  // tasks racing to create it is fine
  if (!fs::is_directory(folder.parent_path())) {
    throw InputError(folder.parent_path().string(), 0, "--variant-cache",
                     "cannot create the folder: " + ec.message());
  }
  staging_ = std::make_unique<StagingDir>(folder, "--variant-cache");
  fs::create_directories(output_dir());
}

void VariantCache::Entry::commit(const json& key, const json& result) {
  write_json_atomic(staging_->path() / "key.json", key);
  write_json_atomic(staging_->path() / "result.json", result);
  staging_->commit();
}

VariantCache::Entry VariantCache::begin_entry(const std::string& scenario, const std::string& stage,
                                              const std::string& label) const {
  return Entry(folder(scenario, stage, label));
}

json VariantCache::restore(const std::string& scenario, const std::string& stage,
                           const std::string& label, const fs::path& dest) const {
  const fs::path dir = folder(scenario, stage, label);
  json result = load_stage_result(dir / "result.json", dir / "output");
  fs::create_directories(dest);
  fs::copy(dir / "output", dest, fs::copy_options::recursive);
  return result;
}

}  // namespace omni3d
