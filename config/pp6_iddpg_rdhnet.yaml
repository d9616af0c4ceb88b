# Predator-prey: 6 learning predators, 2 scripted prey, 4 obstacles (Table 1 row pp6 where present).
# IDDPG with RDHNet's invariant encoder as its actor: per reference a force in that reference's
# frame, turned back into the world's and averaged by the references' weights, so turning the
# world turns the action. The critics stay as in the MLP preset (pp6_iddpg.yaml).
seed: 0
sim:
  scenario: predator_prey
  num_agents: 6
  num_prey: 2
  num_obstacles: 4
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet's encoder as the actor (the utility's inputs in pp6.yaml)
  references: random    # as the task's RDHNet utility: 1 random reference entity per forward call
  num_references: 1
learner:
  algorithm: iddpg
  t_max: 500000
