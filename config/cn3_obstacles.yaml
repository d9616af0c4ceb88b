# Cooperative navigation with 3 agents, 3 landmarks and 2 immovable obstacles (radius 0.2): the
# paper's text mentions obstacles, the authors' code has none (see cn3.yaml for the comparable task).
seed: 0
sim:
  scenario: navigation
  num_agents: 3
  num_obstacles: 2
  reward: authors
  episode_limit: 25
  frame: world
