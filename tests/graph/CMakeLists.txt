# Unit tests for graph/: hand-computed evaluation of every node, every validation error,
# baking and the three.js recipe.
foreach(unit graph_evaluate graph_validate graph_bake graph_recipe graph_trace graph_branch graph_fused mix mix_slerp mix_batch)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${unit}_test.cpp)
    kinema_test(${unit}_test SOURCES ${unit}_test.cpp LIBS kinema_graph kinema_model)
  endif()
endforeach()
