world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2255524623995536, -0.5034508923088481, -0.4265811581224914]
          orientation: [0, 0, -0.550453081144985, 0.8348661003166868]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.5504530811449853, 0.8348661003166868]
          position: [0.1671796611158365, -0.528474085334098, -0.5365811581224915]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [0.3050806449364311, -0.8501623174180709, -0.1765811581224914]
          orientation: [0, 0, -0.5504530811449853, 0.8348661003166868]
      id: side_back
    - id: side_cap
      primitive_poses:
        - orientation: [0.2107745306956589, 0.3196793995992108, -0.5085004343675946, 0.7712369849338661]
          position: [0.206579942207435, -0.6203850087866617, 0.3734188418775087]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.5504530811449853, 0.8348661003166868]
          position: [0.02927867729524193, -0.2067858532501251, -0.2765811581224915]
      id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.5504530811449853, 0.8348661003166868]
          position: [-0.1545085709681365, -0.6663750691546926, -0.1765811581224914]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5504530811449853, 0.8348661003166868]
          position: [0.4888678931998096, -0.3905731015135034, -0.1765811581224914]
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
name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world