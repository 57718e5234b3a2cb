"""The transport teacher on an MPE-like floor: viscous damping, no Coulomb stiction.

    source .venv/bin/activate && source install/setup.bash
    KEEP=0.75 python benchmarks/teacher_viscous_floor.py --schemes full nocom --steps 150 \
        --seeds 1000:1100 --out /tmp/viscous_k75
    KEEP=0.75 python benchmarks/teacher_viscous_floor.py --schemes full --steps 150 300 \
        --seeds 1000:1100 --teacher-set brake_acc=0.15 --out /tmp/viscous_k75_b015

The paper simulated with the MADDPG particle world, where every body keeps ``KEEP`` = 0.75 of
its velocity per 0.1 s step and nothing sticks. This script asks what the transport teacher
(``core.teacher``, tuned to the task's Coulomb floor) reaches there: it patches
``etcc_sim.physics.World`` so that the space's damping keeps ``KEEP`` per 0.1 s (pymunk damps the
payload's linear *and* angular velocity alike, the agents too, whose drive joints make up for
it) and the payload's floor friction joints carry no force (``MU`` > 0 keeps that share of the
task's Coulomb coefficient, scaled from 0.1), then runs ``python -m etcc_sim.teacher_eval`` with
the remaining arguments. A probe for docs/method.md ("Transport: what a controller reaches in
15 s"), not a task option: the world's friction reading (``WorldState.friction``) is not the
damping's, so nothing but the payload's motion is meaningful here.
"""
import os
import sys

from etcc_sim import physics, teacher_eval

KEEP = float(os.environ.get("KEEP", "0.75"))   # velocity kept per 0.1 s (MPE: 1 - 0.25)
MU = float(os.environ.get("MU", "0"))          # residual Coulomb, as a share of 0.1

_new_space = physics.World._new_space
_add_ground_joints = physics.World._add_ground_joints


def _damped_space(self):
    space = _new_space(self)
    space.damping = KEEP ** (1.0 / 0.1)          # pymunk: velocity kept per second
    return space


def _weak_ground(self):
    mu = self.ground_mu
    self.ground_mu = MU * mu / 0.1 if MU else 1e-9
    _add_ground_joints(self)
    self.ground_mu = mu


physics.World._new_space = _damped_space
physics.World._add_ground_joints = _weak_ground

if __name__ == "__main__":
    sys.exit(teacher_eval.main(sys.argv[1:]))
