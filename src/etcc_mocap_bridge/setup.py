from setuptools import find_packages, setup

package_name = "etcc_mocap_bridge"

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
    description="OptiTrack NatNet bridge of etcc.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "bridge_node = etcc_mocap_bridge.bridge_node:main",
            "natnet_emulator = etcc_mocap_bridge.emulator_node:main",
            "wrench_estimator = etcc_mocap_bridge.wrench_node:main",
            "goal_publisher = etcc_mocap_bridge.goal_node:main",
        ],
    },
)
