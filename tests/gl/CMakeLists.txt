# The GL plumbing and frame output of the delegate. The sources under test are compiled in
# directly, so these tests build while the rest of hds_delegate is still in progress.
set(HDS_GL_SOURCES
  ${CMAKE_SOURCE_DIR}/delegate/egl_context.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_program.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_framebuffer.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_buffer.cpp)
set(HDS_OUTPUT_SOURCES
  ${CMAKE_SOURCE_DIR}/delegate/image_writer.cpp
  ${CMAKE_SOURCE_DIR}/delegate/frame_spec.cpp)

# Real EGL + OpenGL 4.5 (llvmpipe on a machine without GPU); never skipped.
hds_add_test(gl_context_tests
  SOURCES egl_context_test.cpp gl_draw_test.cpp gl_program_test.cpp ${HDS_GL_SOURCES}
  LIBS PkgConfig::EPOXY OpenGL::EGL glm::glm
  LABELS gl)

hds_add_test(gl_output_tests
  SOURCES image_writer_test.cpp frame_spec_test.cpp ${HDS_OUTPUT_SOURCES}
  LIBS OpenImageIO::OpenImageIO
  LABELS gl)
