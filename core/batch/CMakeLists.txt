# core/batch: episodes, seeding, worker pool, CSV and manifest writers, merge.
ab_module(batch SOURCES episode_row.cpp DEPS ab_sim ab_stack ab_score ab_scenario nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
