// mocapkf merge --db OUT SHARD...: join the shard indexes of a cluster run into one index.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_policy.hpp"
#include "cli/progress.hpp"
#include "cli/text_output.hpp"
#include "db/merge.hpp"

namespace mocapkf::cli {

namespace {

struct MergeArgs {
  std::string db;
  std::vector<std::string> shards;
  bool json = false;
};

int run_merge_command(const MergeArgs& a) {
  const std::vector<std::filesystem::path> files(a.shards.begin(), a.shards.end());
  const db::MergeReport report = db::merge_shards(a.db, files);
  int copied = 0;
  for (const auto& s : report.shards) copied += s.copied;
  if (a.json) {
    nlohmann::json shards = nlohmann::json::array();
    for (const auto& s : report.shards)
      shards.push_back({{"index", s.index},
                        {"file", s.file.string()},
                        {"copied", s.copied},
                        {"clips", s.clips},
                        {"failures", s.failures},
                        {"host", s.host}});
    std::cout << json_text(nlohmann::json{{"shards", report.count},
                                          {"copied", copied},
                                          {"clips", report.clips},
                                          {"failures", report.failures},
                                          {"seconds", report.seconds},
                                          {"per_shard", shards}})
              << '\n';
  } else {
    std::cout << "merged " << report.count << " shard" << (report.count == 1 ? "" : "s") << " (" << copied
              << " copied, " << report.count - static_cast<std::uint32_t>(copied) << " unchanged): " << report.clips
              << " clips, " << report.failures << " failures in " << human_duration(report.seconds) << " → " << a.db
              << '\n';
  }
  return kExitOk;  // files that failed to index are data here (query --failures), not a failed merge
}

}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand("merge", "Merge the shard indexes of 'index --shard I/N' into one index");
  cmd->add_option("--db", a->db, "Merged index to create or update (an earlier merge of the same shards)")->required();
  cmd->add_option("shards", a->shards, "Every shard file, 0..N-1, in any order")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", a->json, "Print the summary as JSON: shards, copied, clips, failures, seconds, per_shard");
  cmd->footer(
      "Only shards that changed since the last merge are copied again. Exit codes: 0 merged (files that failed to "
      "index are "
      "listed by 'mocapkf query --failures'), 4 fatal (a shard missing, given twice, of another N or other parameters, "
      "incomplete or corrupt; the merged index is then left as it was).");
  set_command(cmd, exit_code, OnError::Fatal, [a] { return run_merge_command(*a); });
}

}  // namespace mocapkf::cli
