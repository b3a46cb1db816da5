robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.8604048599571521, -0.0932975510412405, 0.3890230917989035]
          orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
    - primitive_poses:
        - orientation: [0, 0, -0.01915254432104828, 0.9998165732003197]
          position: [0.8975219863016547, 0.4152639852554663, 0.4390230917989034]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
    - id: Object1
      primitive_poses:
        - position: [1.308274449589579, -0.2041160297907216, 0.4390230917989034]
          orientation: [0, 0, 0.3930023017094931, 0.9195374874636926]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.1227967963247522, 0.9924318348442766]
          position: [1.032481219217931, -0.3422393756439596, 0.4890230917989035]
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.7331544048740921, 0.1917629045293329, 0.4890230917989035]
          orientation: [0, 0, -0.723767883004704, 0.6900435142300005]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.6847380323266774, -0.3120932348229433, 0.4890230917989035]
          orientation: [0, 0, -0.5814705089770996, 0.8135674816448312]
    - primitive_poses:
        - position: [1.126942348608049, -0.007075135681557543, 0.4890230917989035]
          orientation: [0, 0, -0.3126464040129989, 0.9498695837101748]
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.688237347887077, 0.590925432039353, -0.06097690820109661]
          orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
    - primitive_poses:
        - position: [0.8148001544686556, 0.8079679835202794, -0.06097690820109661]
          orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [1.278268083978661, -1.058900377750999, -0.06097690820109661]
          orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
      id: table_leg_right_back
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
          position: [0.404830890560239, -0.8418578262700726, -0.06097690820109661]
    - id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1214788655180131, 0.9925940183340097]
          position: [1.046534119223658, -0.1254661971153598, 0.2890230917989034]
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""