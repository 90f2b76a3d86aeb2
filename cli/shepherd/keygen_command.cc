// shepherd keygen --out DIR --name NAME: a CURVE key pair for the master, a worker or a client
// (docs/security.md): DIR/NAME.key (public and secret key, mode 0600) and DIR/NAME.pub.
#include <iostream>
#include <memory>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/curve/curve.h"

namespace shepherd::cli {
namespace {

struct KeygenOptions {
  std::string out = ".";
  std::string name;
  bool force = false;
};

void RunKeygen(const KeygenOptions& o) {
  auto keys = shepherd::GenerateCurveKeyPair();
  if (!keys.ok()) ExitWithError(keys.status());
  if (absl::Status st = shepherd::WriteCurveKeyFiles(o.out, o.name, *keys, o.force); !st.ok()) {
    ExitWithError(st);
  }
  const std::string base = o.out + "/" + o.name;
  std::cout << "wrote " << base << ".key (secret: keep it on this machine, mode 0600) and "
            << base << ".pub\n"
            << "public key: " << keys->public_key << "\n";
}

}  // namespace

void AddKeygenCommand(CLI::App& app) {
  auto o = std::make_shared<KeygenOptions>();
  CLI::App* cmd = app.add_subcommand(
      "keygen",
      "Make a CURVE key pair: NAME.key (secret, for --curve-secret-key or --curve-key) and "
      "NAME.pub (for the master's --curve-allowed-dir, or --curve-master-key)");
  cmd->add_option("--name", o->name,
                  "the key's name, e.g. master, worker-node7, alice (letters, digits, . _ -); "
                  "in the master's allowed folder it names the peer in the log")
      ->required();
  cmd->add_option("--out", o->out, "folder to write the two files to (created if missing)")
      ->capture_default_str();
  cmd->add_flag("--force", o->force, "replace existing NAME.key / NAME.pub files");
  cmd->callback([o] { RunKeygen(*o); });
}

}  // namespace shepherd::cli
