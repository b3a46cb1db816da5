robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6822349093327853, 0.7311330443138826]
          position: [0.2372327413459563, 0.9821074935487725, 0.7502368233763018]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.6822349093327853, 0.7311330443138826]
          position: [0.1695940600006894, 0.7863139264853063, 0.7502368233763018]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.6822349093327853, 0.7311330443138826]
          position: [0.09107524135618994, 0.5912740994237791, 0.7502368233763018]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.01627572575599741, 1.099909399270854, 0.6702368233763017]
          orientation: [0, 0, 0.6822349093327854, 0.7311330443138827]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - position: [-0.01627572575599741, 1.099909399270854, 0.9702368233763018]
          orientation: [0, 0, 0.6822349093327854, 0.7311330443138827]
    - primitive_poses:
        - position: [0.4825287604416877, 1.065353870783168, 0.8202368233763017]
          orientation: [0, 0, 0.6822349093327854, 0.7311330443138827]
      id: side_left
      primitives:
        - dimensions: [1.2, 0.04, 0.34]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      primitive_poses:
        - position: [-0.5150802119536826, 1.13446492775854, 0.8202368233763017]
          orientation: [0, 0, 0.6822349093327854, 0.7311330443138827]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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