world:
  collision_objects:
    - primitive_poses:
        - position: [0.2452355348367271, 0.5149022184345483, -0.432351716164076]
          orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [0.110678135401935, 0.5496262816617485, -0.5423517161640761]
          orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.1981344338825837, 0.8885236051331262, -0.182351716164076]
          orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
    - id: side_cap
      primitive_poses:
        - orientation: [-0.2345036495258443, 0.3027025927823334, 0.5657477079944649, 0.7302798844148197]
          position: [0.1356656492535489, 0.6464540883678564, 0.367648283835924]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
          position: [0.02322183692128629, 0.2107289581903708, -0.2823517161640761]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
          position: [0.4495754588733128, 0.4621699831810998, -0.182351716164076]
    - primitive_poses:
        - orientation: [0, 0, 0.6124234080617187, 0.7905299293879199]
          position: [-0.2282191880694428, 0.6370825801423973, -0.182351716164076]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""