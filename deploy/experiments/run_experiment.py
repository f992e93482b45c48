#!/usr/bin/env python3
"""Entry point of `pioneer-mesh experiment NAME [ARGS]`: runs experiment NAME (qos-loss is
pmesh_experiments/qos_loss.py, whose main(argv) takes ARGS)."""

import importlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


def main(argv):
    experiments = sorted(p.stem.replace("_", "-") for p in
                         (Path(__file__).resolve().parent / "pmesh_experiments").glob("*.py")
                         if (p.read_text().find("\ndef main(argv)") >= 0))
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: pioneer-mesh experiment NAME [ARGS...]   (NAME --help for its options)\n"
              f"experiments: {', '.join(experiments)}")
        return 0 if argv else 2
    name = argv[0]
    if name not in experiments:
        print(f"experiment: unknown experiment '{name}' (the experiments: {', '.join(experiments)})",
              file=sys.stderr)
        return 2
    module = importlib.import_module("pmesh_experiments." + name.replace("-", "_"))
    return module.main(argv[1:])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
