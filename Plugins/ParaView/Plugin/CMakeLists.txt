# Our modules, built here against ParaView's VTK (without their tests, which
# belong to the toolkit's own build), with the server-manager descriptions
# of the classes ParaView shows (Articulate.xml).
set(articulate_modules_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../../Modules")
set(articulate_plugin_modules Core Acquisition Preprocessing Registration Model)
set(articulate_plugin_module_names)
set(articulate_plugin_module_files)
foreach (module IN LISTS articulate_plugin_modules)
  list(APPEND articulate_plugin_module_names "Articulate::${module}")
  list(APPEND articulate_plugin_module_files "${articulate_modules_dir}/${module}/vtk.module")
endforeach ()
vtk_module_scan(
  MODULE_FILES      ${articulate_plugin_module_files}
  REQUEST_MODULES   ${articulate_plugin_module_names}
  PROVIDES_MODULES  articulate_built_modules
  ENABLE_TESTS      OFF
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES           ${articulate_built_modules}
  PACKAGE           ArticulateParaView
  INSTALL_HEADERS   OFF
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  VERSION           "${PROJECT_VERSION}")

paraview_add_plugin(Articulate
  REQUIRED_ON_SERVER
  VERSION           "${PROJECT_VERSION}"
  MODULES           ${articulate_plugin_module_names}
  SERVER_MANAGER_XML Articulate.xml
  # The help pages are made by Qt's xmlpatterns, which Debian ships apart
  # (qtxmlpatterns5-dev-tools); the XML's documentation still reaches the GUI.
  XML_DOCUMENTATION OFF)
