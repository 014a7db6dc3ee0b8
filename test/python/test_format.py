"""Every C++ file of the package is formatted as .clang-format says (Debian's clang-format 14): run
`clang-format -i FILE` on a file this test names."""

import os
import shutil
import subprocess

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))


def cpp_files():
    for top in ("include", "src", "test", "bench"):
        for d, _, names in os.walk(os.path.join(package_dir, top)):
            for n in sorted(names):
                if n.endswith((".cpp", ".h")):
                    yield os.path.join(d, n)


def test_every_cpp_file_is_formatted():
    assert shutil.which("clang-format"), "clang-format is not installed (scripts/setup.sh installs it)"
    files = list(cpp_files())
    assert len(files) > 100
    unformatted = [os.path.relpath(f, package_dir) for f in files
                   if subprocess.run(["clang-format", "--dry-run", "--Werror", f], capture_output=True).returncode]
    assert unformatted == []
