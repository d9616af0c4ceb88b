# Cooperative navigation with 3 agents and 3 landmarks (Table 1 row cn3): the authors' reward,
# no obstacles, world-axis observations.
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 0
  reward: authors
  episode_limit: 25
  frame: world
