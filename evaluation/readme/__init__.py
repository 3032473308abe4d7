"""The README's generated sections, docs/env.md and configs/zoo/ppo.yml, from the registries and the configs."""
