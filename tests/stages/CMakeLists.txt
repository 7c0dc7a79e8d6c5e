# The project's own stages (stages/*.usda): each parses cleanly and holds what it promises.
hds_add_test(test_stages SOURCES test_stages.cpp LIBS hds_schemas glm::glm LABELS stages)
