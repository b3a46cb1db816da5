name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.8061069066135256, 0.819213358477794, 0.1247132180173023]
          orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.3720647724115627, 0.9796950906222717, 0.1247132180173023]
          orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6354260723127969, 0.4205667576147358, 0.1247132180173023]
          orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
    - primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.8587949523009104, 0.9085381848919025, 0.04471321801730221]
          orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
    - id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
          position: [0.8587949523009104, 0.9085381848919025, 0.3447132180173023]
    - primitive_poses:
        - position: [1.206764927878147, 0.5494881938087977, 0.1947132180173021]
          orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
      id: side_left
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.3754330951273412, 0.9268494975361992]
          position: [0.5108249767236741, 1.267588175975007, 0.1947132180173021]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda