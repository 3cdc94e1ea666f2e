"""`python3 -m uavca_report DIR` (with report/ on the path): the same as report/make_report.py."""
import sys

from .cli import main

sys.exit(main())
