#pragma once
// A store of swept variants' results, so that the variants of a sweep can run as separate tasks
// (a Slurm job array) and a later run merges them into the same bytes as a local run.
//
//   VariantCache cache(options.variant_cache);
//   const json key = VariantCache::key(scenario, spec, variant, seed);
//   if (!cache.has(scenario.name, spec.name, variant.label, key)) {   // InputError: another key
//     VariantCache::Entry entry = cache.begin_entry(scenario.name, spec.name, variant.label);
//     json result = run the variant into entry.output_dir();
//     entry.commit(key, result);
//   }
//   json result = cache.restore(scenario.name, spec.name, variant.label, stage_dir / label);
//
// An entry, DIR/<scenario>/<stage>/<label>/: key.json (the scenario, stage, type, label, seed,
// params and their hash), result.json (the stage's result) and output/ (the variant's folder).
// It is built under a staging name and renamed when whole (io/atomic_file.h).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/runner/scenario.h"

namespace omni3d {

class VariantCache {
 public:
  explicit VariantCache(std::filesystem::path root) : root_(std::move(root)) {}

  // What a stored variant must match: names, type, seed and params, with "hash" (FNV-1a 64 of the
  // rest, hex) to tell entries apart at a glance. The whole key is compared, not only the hash.
  static nlohmann::json key(const std::string& scenario, const StageSpec& spec,
                            const SweepVariant& variant, std::uint64_t seed);

  // Whether the entry exists; one stored under another key is an InputError naming its key.json.
  bool has(const std::string& scenario, const std::string& stage, const std::string& label,
           const nlohmann::json& key) const;

  class Entry {
   public:
    explicit Entry(const std::filesystem::path& folder);
    std::filesystem::path output_dir() const { return staging_->path() / "output"; }
    void commit(const nlohmann::json& key, const nlohmann::json& result);

   private:
    std::unique_ptr<StagingDir> staging_;
  };
  Entry begin_entry(const std::string& scenario, const std::string& stage,
                    const std::string& label) const;

  // Copies the entry's output folder to `dest` (created) and returns its result.
  nlohmann::json restore(const std::string& scenario, const std::string& stage,
                         const std::string& label, const std::filesystem::path& dest) const;

  std::filesystem::path folder(const std::string& scenario, const std::string& stage,
                               const std::string& label) const {
    return root_ / scenario / stage / label;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace omni3d
