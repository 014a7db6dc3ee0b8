"""package.xml, rosdep.yaml and scripts/setup.sh agree, as `rosdep check` would have them on Debian
12: every dependency key of package.xml resolves through rosdep.yaml to Debian packages that
setup.sh installs, every package setup.sh installs is one of those or a tool of the checkout named
below, and rosdep.yaml has no key that package.xml does not use."""

import os
import re
import subprocess
import xml.etree.ElementTree as ElementTree

import yaml

package_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))

# What setup.sh installs for working on the checkout, not for the package: a compiler and the
# build tools catkin assumes, the formatter, and the benchmarks' own needs (GAIL_VR_BENCHMARKS,
# PyTorch for the comparison, mujoco-testspeed).
CHECKOUT_TOOLS = {"build-essential", "cmake", "git", "clang-format", "libbenchmark-dev", "python3-torch",
                  "libmujoco-samples"}
DEPENDENCY_TAGS = ("depend", "build_depend", "buildtool_depend", "exec_depend", "test_depend", "build_export_depend")


def package_keys():
    root = ElementTree.parse(os.path.join(package_dir, "package.xml")).getroot()
    return {e.text.strip() for tag in DEPENDENCY_TAGS for e in root.iter(tag)}


def setup_packages():
    text = open(os.path.join(package_dir, "scripts", "setup.sh")).read()
    block = re.search(r"^packages=\((.*?)^\)", text, re.S | re.M).group(1)
    return {word for line in block.splitlines() for word in line.split("#")[0].split()}


def sources():
    return yaml.safe_load(open(os.path.join(package_dir, "rosdep.yaml")))


def test_every_key_resolves_to_packages_that_setup_installs():
    rules, installed = sources(), setup_packages()
    keys = package_keys()
    assert len(keys) >= 35, keys  # the file was read
    unresolved = sorted(k for k in keys if "bookworm" not in rules.get(k, {}).get("debian", {}))
    assert unresolved == [], f"keys of package.xml without a Debian 12 rule in rosdep.yaml: {unresolved}"
    missing = sorted({p for k in keys for p in rules[k]["debian"]["bookworm"]} - installed)
    assert missing == [], f"packages the keys need that scripts/setup.sh does not install: {missing}"


def test_setup_installs_nothing_the_package_does_not_declare():
    rules, keys = sources(), package_keys()
    declared = {p for k in keys for p in rules[k]["debian"]["bookworm"]}
    undeclared = sorted(setup_packages() - declared - CHECKOUT_TOOLS)
    assert undeclared == [], f"scripts/setup.sh installs {undeclared}: no key of package.xml needs them"
    unused = sorted(set(rules) - keys)
    assert unused == [], f"rosdep.yaml keys that package.xml does not use: {unused}"


def test_every_resolved_package_exists_in_the_archive():
    packages = sorted({p for rule in sources().values() for p in rule["debian"]["bookworm"]} | CHECKOUT_TOOLS)
    out = subprocess.run(["dpkg-query", "-W", "-f", "${Package} ${Status}\n", *packages], capture_output=True,
                         text=True)
    installed = {line.split()[0] for line in out.stdout.splitlines() if line.endswith("install ok installed")}
    assert sorted(set(packages) - installed) == []  # setup.sh ran: each is a real, installed package
