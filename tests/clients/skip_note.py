"""A client check that cannot run exits 77 (ctest's skip) with its reason, also written to the
file $RSPH_SKIP_NOTE, which ctest prints after its summary (it never shows a skipped test's output)."""
import os
import sys


def skip(test, why):
    msg = f"{test} skipped: {why} (RSPH_CLIENTS=1 bash tests/setup.sh installs it)"
    print(msg)
    note = os.environ.get("RSPH_SKIP_NOTE")
    if note:
        try:
            os.makedirs(os.path.dirname(note), exist_ok=True)
            with open(note, "w") as f:
                f.write(msg + "\n")
        except OSError as e:
            print(f"(cannot write {note}: {e})")
    sys.exit(77)
