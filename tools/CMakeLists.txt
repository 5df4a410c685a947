# docgen: the results docs' generated regions, filled and checked from docs/results/ (docs/reproduction.md)
add_executable(docgen docgen/docgen.cpp)
target_link_libraries(docgen PRIVATE battswarm_analysis)
