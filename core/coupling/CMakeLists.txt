# module coupling
