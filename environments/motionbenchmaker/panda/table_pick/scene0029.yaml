fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
          position: [0.5289991145729783, 0.7563946903604426, 0.3323138697879579]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.8295060680052007, 0.5584977020029284]
          position: [0.1434379325563424, 1.014365055128436, 0.3823138697879578]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.7473754480032863, 0.6644019413893122]
          position: [0.8881007866725547, 1.217623774878949, 0.3823138697879578]
    - id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.4362772055534953, 0.8998123137157178]
          position: [0.8152965078462168, 0.6848208644508448, 0.4323138697879579]
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.8414627567395443, 0.540315120110743]
          position: [0.1935411724100017, 0.6462898995656449, 0.4323138697879579]
    - id: Object4
      primitive_poses:
        - position: [0.5807175545249817, 0.465857898556758, 0.4323138697879579]
          orientation: [0, 0, -0.1476458863107144, 0.9890402884895658]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.4700366928973383, 0.8826468757833641]
          position: [0.4290979067354647, 0.9569302065003836, 0.4323138697879579]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.2084067051997604, 1.765798901788498, -0.1176861302120422]
          orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
          position: [-0.2996197657431792, 1.022893049865617, -0.1176861302120422]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
          position: [1.611673314387426, 0.8061933455629459, -0.1176861302120422]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
          position: [1.103646843444486, 0.06328749364006406, -0.1176861302120422]
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      id: table_top
      primitive_poses:
        - position: [0.6560267743221233, 0.9145431977142812, 0.2323138697879578]
          orientation: [0, 0, 0.4666509098870021, 0.8844415912323623]
name: ""