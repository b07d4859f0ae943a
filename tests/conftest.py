import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# derive/ (build-time SymPy code) is importable in the tests; the runtime never imports it.
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
