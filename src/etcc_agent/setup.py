from glob import glob

from setuptools import find_packages, setup

package_name = "etcc_agent"
# the task files live at the repository root (one per task, read by training, sim and agents);
# install them so that an installed workspace finds them (core.task.task_path)
task_files = sorted(glob("../../config/tasks/*.yaml"))

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config/tasks", task_files),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="etcc developers",
    maintainer_email="etcc-dev@example.org",
    description="Per-robot agent node and ROS-free algorithm core of etcc.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "agent_node = etcc_agent.agent_node:main",
            "cmd_watchdog = etcc_agent.cmd_watchdog:main",
            "estop_node = etcc_agent.estop:node_main",
        ],
    },
)
