robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
          position: [0.553620993913697, 0.2015472270952974, -0.3851248162943313]
      id: Can1
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
          position: [0.5455413392749245, 0.2381502951987984, -0.4951248162943314]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [0.8873139551617397, 0.3135921869425992, -0.1351248162943313]
          orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
      id: side_back
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.6431906580997289, 0.259705121411313, 0.4148751837056687]
          orientation: [-0.0415125766825035, 0.3806540782590755, 0.1001504460956481, 0.9183403872359941]
    - id: side_front
      primitive_poses:
        - position: [0.2037687233881091, 0.1627084034549976, -0.2351248162943314]
          orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.6]
    - primitive_poses:
        - orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
          position: [0.6209832310187253, -0.1036223206880169, -0.1351248162943313]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.4700994475311238, 0.5799229110856138, -0.1351248162943313]
          orientation: [0, 0, 0.1084131259395192, 0.9941059270138278]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world