# Cooperative navigation with 3 agents and 3 landmarks (Table 1 row cn3): the authors' reward,
# FACMAC with RDHNet as its actor and as its per-agent critic: the actor as in cn3_facmac_rdhnet.yaml,
# the critic Q_i(o_i, a_i) RDHNet's invariant utility (the one COMIX maximises by CEM), on
# the same inputs: every network but the mixer (on the world state) is rotation invariant.
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in cn3.yaml)
  references: random    # as the task's RDHNet utility: 3 random reference entities per forward call
  num_references: 3
learner:
  algorithm: facmac
  critic: rdhnet        # RDHNet's utility as the critic
  t_max: 500000
