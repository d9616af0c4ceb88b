# Cooperative navigation with 7 agents and 7 landmarks (Table 1 row cn7): the authors' reward,
# FACMAC with RDHNet's invariant encoder as its actor: per reference a force in that reference's
# frame, turned back into the world's and averaged by the references' weights, so turning the
# world turns the action. The critics stay as in the MLP preset (cn7_facmac.yaml).
seed: 0
sim:
  scenario: navigation
  num_agents: 7
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in cn7.yaml)
  references: random    # as the task's RDHNet utility: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: facmac
  t_max: 500000
