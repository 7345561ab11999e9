"""Packaging of the sesn_curriculum ament_python package."""

from glob import glob

from setuptools import find_packages, setup

PACKAGE = "sesn_curriculum"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/config", glob("config/*.yaml")),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="SESN developers",
    maintainer_email="dev@sesn.invalid",
    description="ROS 2 curriculum node: serves next goals from the sesn automatic curriculum.",
    license="Apache-2.0",
    entry_points={"console_scripts": [f"curriculum_node = {PACKAGE}.curriculum_node:main"]},
)
