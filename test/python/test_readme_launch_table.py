"""The README's table of train.launch's arguments is the launch file's: every settable argument, its default
and its doc=, in the file's order (rewrite the table with `python3 test/python/test_readme_launch_table.py`)."""

import os
import re
import sys
import xml.etree.ElementTree as ElementTree

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
README = os.path.join(package_dir, "README.md")
BEGIN, END = "<!-- train.launch arguments: begin -->", "<!-- train.launch arguments: end -->"


def launch_table():
    root = ElementTree.parse(os.path.join(package_dir, "launch", "train.launch")).getroot()
    rows = ["| argument | default | what it does |", "|---|---|---|"]
    for e in root.findall("arg"):
        if e.get("value") is None:
            rows.append(f"| `{e.get('name')}` | `{e.get('default')}` | {e.get('doc', '').replace('|', '&#124;')} |")
    return "\n".join(rows)


def readme_table():
    text = open(README).read()
    m = re.search(re.escape(BEGIN) + r"\n(.*?)\n" + re.escape(END), text, re.S)
    return m.group(1) if m else None


def test_the_readme_lists_every_argument_as_the_launch_file_declares_it():
    assert readme_table() == launch_table()


def test_every_argument_has_a_doc():
    root = ElementTree.parse(os.path.join(package_dir, "launch", "train.launch")).getroot()
    assert [e.get("name") for e in root.findall("arg") if e.get("value") is None and not e.get("doc")] == []


if __name__ == "__main__":  # rewrite the README's table from the launch file
    text = open(README).read()
    new = f"{BEGIN}\n{launch_table()}\n{END}"
    text = re.sub(re.escape(BEGIN) + r".*?" + re.escape(END), lambda _: new, text, flags=re.S)
    open(README, "w").write(text)
    sys.exit(0)
