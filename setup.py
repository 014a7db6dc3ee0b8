# The study runner's Python package (scripts/gail_vr_study), installed by catkin into the devel
# space's Python path (catkin_python_setup() in CMakeLists.txt): `from gail_vr_study import spec`
# works wherever devel/setup.bash is sourced.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["gail_vr_study"], package_dir={"": "scripts"}))
