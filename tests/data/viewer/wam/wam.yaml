# The Barrett WAM of Debian's dart-doc (third-party URDF, DAE visual meshes), for the viewer's
# page tests: tests/viewer/page_tests.sh writes WAM_FOLDER as dart-doc's urdf/wam folder.
urdf: WAM_FOLDER/wam.urdf
packages: {herb_description: WAM_FOLDER}
manipulators:
  H1: {base: /wam_base, tip: /wam7}
start_deg:
  H1: [0, 30, 0, 90, 0, 30, 0]
collision:
  # the collision meshes of the links on either side of the small wrist and shoulder links
  # always overlap
  disabled_pairs: [[/wam1, /wam3], [/wam4, /wam6]]
