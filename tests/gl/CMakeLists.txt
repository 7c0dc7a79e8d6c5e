# The GL plumbing and frame output of the delegate. The sources under test are compiled in
# directly, so these tests build while the rest of hds_delegate is still in progress.
set(HDS_GL_SOURCES
  ${CMAKE_SOURCE_DIR}/delegate/egl_context.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_program.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_framebuffer.cpp
  ${CMAKE_SOURCE_DIR}/delegate/gl_buffer.cpp)

# Real EGL + OpenGL 4.5 (llvmpipe on a machine without GPU); never skipped.
hds_add_test(gl_context_tests
  SOURCES egl_context_test.cpp gl_draw_test.cpp gl_program_test.cpp ${HDS_GL_SOURCES}
  LIBS PkgConfig::EPOXY OpenGL::EGL glm::glm
  LABELS gl)

# OpenImageIO pulls in ~260 shared libraries (seconds per process on a busy machine), so the
# frame-spec tests, which need none of them, have their own binary.
hds_add_test(gl_output_tests
  SOURCES image_writer_test.cpp png_writer_test.cpp ${CMAKE_SOURCE_DIR}/tools/image_writer.cpp
          ${CMAKE_SOURCE_DIR}/tools/png_writer.cpp ${CMAKE_SOURCE_DIR}/tools/eight_bit.cpp
          ${CMAKE_SOURCE_DIR}/base/temporary_file.cpp
  LIBS OpenImageIO::OpenImageIO PNG::PNG
  LABELS gl)

hds_add_test(gl_frame_spec_tests
  SOURCES frame_spec_test.cpp ${CMAKE_SOURCE_DIR}/tools/frame_spec.cpp
  LABELS gl)
