# The WAM's hand brought above a marker on a table, and lowered towards it within a cylinder
# about it (the viewer's page tests: a third-party robot with meshes). The robot defaults to
# the page test's copy of wam.yaml (it names dart-doc's folder).
strategy: wam_reach
scene: wam_scene.yaml
nodes:
  - id: start
  - id: above
    constraints:
      - {object: H1, quantity: position,
         region: {type: box, frame: world, min: [0.3, -0.3, 0.0], max: [0.7, 0.3, 0.5]}}
  - id: end
    constraints:
      - {object: H1, quantity: position,
         region: {type: cylinder, frame: Marker, radius: [0, 0.25], z: [0.15, 0.6]}}
arcs:
  - from: start
    to: above
    duration: [0.5, 10]
  - from: above
    to: end
    duration: [0.5, 10]
    constraints:
      - {object: H1, quantity: position,
         region: {type: sphere, frame: world, radius: [0.2, 1.2]}}
