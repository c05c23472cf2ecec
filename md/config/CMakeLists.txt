# The typed run configuration: schema, TOML loading and validation, serialisation.
target_sources(haff_md_config PRIVATE
  config.cpp
  schema.cpp
  load.cpp
  validate.cpp
  work_estimate.cpp
  serialise.cpp
  species.cpp
)
