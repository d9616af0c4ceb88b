# Predator-prey: 3 learning predators, 1 scripted prey, 2 obstacles (Table 1 row pp3 where present).
# FACMAC with RDHNet's invariant encoder as its actor: per reference a force in that reference's
# frame, turned back into the world's and averaged by the references' weights, so turning the
# world turns the action. The critics stay as in the MLP preset (pp3_facmac.yaml).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 3
  num_prey: 1
  num_obstacles: 2
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in pp3.yaml)
  references: random    # as the task's RDHNet utility: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: facmac
  t_max: 500000
