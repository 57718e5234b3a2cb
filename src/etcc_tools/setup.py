from setuptools import find_packages, setup

package_name = "etcc_tools"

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
    description="etcc command line, launcher, recorder and analysis.",
    license="BSD-3-Clause",
    entry_points={
        "console_scripts": [
            "echo = etcc_tools.echo:main",
            "recorder = etcc_tools.recorder:main",
        ],
    },
)
