# Cooperative navigation with 5 agents and 5 landmarks (Table 1 row cn5): the authors' reward,
# FACMAC with RDHNet as its actor and as its per-agent critic: the actor as in cn5_facmac_rdhnet.yaml,
# the critic Q_i(o_i, a_i) RDHNet's invariant utility (the one COMIX maximises by CEM), on
# the same inputs: every network but the mixer (on the world state) is rotation invariant.
seed: 0
sim:
  scenario: navigation
  num_agents: 5
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in cn5.yaml)
  references: random    # as the task's RDHNet utility: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: facmac
  critic: rdhnet        # RDHNet's utility as the critic
  t_max: 500000
