"""The commands of the README's "Using it" block and of docs/OWN_ROBOT.md work from any directory:
none names a shipped file by a path relative to the repository's root (the launch files and the
tools read relative paths from the caller's directory), and the ones that only read shipped files
run, as written, from a directory outside the repository."""

import os
import re
import subprocess

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
SHIPPED = ("data/", "config/", "test/", "models/", "launch/", "scripts/")


def commands(path, block_pattern):
    """The shell commands of the code blocks of `path` that follow `block_pattern`, continuation
    lines joined, comments dropped."""
    text = open(os.path.join(package_dir, path)).read()
    out = []
    for block in re.findall(block_pattern, text, re.S):
        joined = re.sub(r"\\\n\s*", " ", block)
        for line in joined.splitlines():
            line = line.split("  #")[0].strip()
            if line.startswith(("rosrun ", "roslaunch ", "rostopic ", "rosservice ")):
                out.append(line)
    return out


def readme_commands():
    return commands("README.md", r"## Using it\n\n```bash\n(.*?)```")


def own_robot_commands():
    return commands("docs/OWN_ROBOT.md", r"```\n(.*?)```")


def test_no_command_names_a_shipped_file_relative_to_the_repository():
    found = readme_commands() + own_robot_commands()
    assert len(found) >= 25, found  # the blocks were found
    relative = [(c, word) for c in found for word in re.split(r"[\s=]", c) if word.startswith(SHIPPED)]
    assert relative == [], relative


def test_the_commands_that_read_shipped_files_run_from_outside_the_repository(tmp_path):
    by_tool = {c.split()[2]: c for c in readme_commands() if c.startswith("rosrun ")}
    inspect = subprocess.run(["bash", "-c", by_tool["inspect_demonstrations"]], capture_output=True, text=True,
                             cwd=tmp_path, timeout=60)
    assert inspect.returncode == 0, inspect.stdout + inspect.stderr
    assert "trajectories:  10 (4 terminated, 6 truncated)" in inspect.stdout
    # The study line as written, asked for its commands instead of running them.
    study = subprocess.run(["bash", "-c", by_tool["study"] + f" --root {tmp_path / 'studies'} --print-commands"],
                           capture_output=True, text=True, cwd=tmp_path, timeout=60)
    assert study.returncode == 0, study.stdout + study.stderr
    assert study.stdout.count("--run ") == 18, study.stdout
