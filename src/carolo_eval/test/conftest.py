import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
for p in (ROOT / "carolo_eval" / "src", ROOT / "carolo_sim" / "src"):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))
