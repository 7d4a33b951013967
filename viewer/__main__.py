"""``python -m viewer``: see viewer.commands."""

import sys

if __name__ == "__main__":
    try:
        from .cli import main
    except KeyboardInterrupt:  # Ctrl+C while numpy loads: still one line, not a traceback
        print("error: interrupted (Ctrl+C)", file=sys.stderr)
        sys.exit(130)
    sys.exit(main())
