fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5945964032463555, -0.03650689971930747, -0.3815458411919976]
          orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
      id: Can1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.5661212036267734, -0.1557016508559751, -0.4915458411919977]
          orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
          position: [0.9065418267174132, -0.2370269198354285, -0.1315458411919976]
    - id: side_cap
      primitive_poses:
        - orientation: [0.04479375132069023, 0.3802819232631329, -0.1080663869982187, 0.9174425511622317]
          position: [0.6633842387955277, -0.1789374419929618, 0.4184541588080024]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
          position: [0.2257005805361335, -0.07437638187652175, -0.2315458411919977]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.4847959346473201, -0.496122273946615, -0.1315458411919976]
          orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.1169821531526438, 0.9931340170610266]
          position: [0.6474464726062268, 0.1847189722346648, -0.1315458411919976]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
name: ""