"""Unit tests of report/uavca_report (plain unittest; CTest runs them as report_unit):

    /usr/bin/python3 -m unittest discover -s report/tests -t report
"""
