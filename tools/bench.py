#!/usr/bin/env python3
"""Runs every benchmark `src/<pkg>/bench/bench_*.py` in turn; each writes bench-results/<name>.json."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

WS = Path(__file__).resolve().parent.parent


def main() -> int:
    benches = sorted(WS.glob("src/*/bench/bench_*.py"))
    failed = []
    for b in benches:
        print(f"\n### {b.relative_to(WS)}", flush=True)
        if subprocess.run([sys.executable, str(b)], cwd=WS).returncode != 0:
            failed.append(b.name)
    print(f"\n{len(benches) - len(failed)} benchmarks ran, {len(failed)} failed {failed if failed else ''}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
