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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.9839119054155375, 0.3366537255247793, 0.04653285374197658]
          orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6349279294509463, 0.7120711219254763, 0.04653285374197658]
          orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.611515713041392, 0.1902522887279737, 0.04653285374197658]
          orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
    - primitive_poses:
        - orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
          position: [1.03743174317423, 0.4823295816277796, -0.03346714625802349]
      id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
          position: [1.03743174317423, 0.4823295816277796, 0.2665328537419765]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
          position: [1.207981236745966, 0.01231589007994374, 0.1165328537419764]
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
    - primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
      id: side_right
      primitive_poses:
        - position: [0.8668822496024933, 0.9523432731756155, 0.1165328537419764]
          orientation: [0, 0, 0.1731655521521647, 0.9848927309853779]
robot_model_name: panda