# Cooperative navigation with 10 agents and 10 landmarks (a team past the paper's 7): the
# authors' reward, no obstacles, world-axis observations. RDHNet with the 3 nearest entities as
# references, so that its cost grows linearly with the team (bench/RESULTS.md, team size).
seed: 0
sim:
  scenario: navigation
  num_agents: 10
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
policy:
  network: rdhnet       # RDHNet utility inside COMIX
  references: nearest   # the 3 nearest entities, not all 19
  num_references: 3
learner:
  algorithm: comix      # QMIX mixer, CEM targets
  t_max: 500000         # env steps
