from setuptools import find_packages, setup

package_name = "etcc_training"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="etcc developers",
    maintainer_email="etcc-dev@example.org",
    description="Trainer (MADDPG, DAgger, sweeps) and evaluation of etcc, above the simulator.",
    license="BSD-3-Clause",
)
