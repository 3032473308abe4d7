"""The generated sections of README.md, docs/env.md and CONTRIBUTING.md, and configs/zoo/ppo.yml, from the
registries, the configs and the committed records."""
