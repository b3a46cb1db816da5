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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
          position: [0.8956138336869862, 0.5034911988071468, 0.03176410074494723]
    - primitive_poses:
        - position: [0.602795695300028, 0.5792475618681834, 0.03176410074494723]
          orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
          position: [0.5721867559150209, 0.2677193004565261, 0.03176410074494723]
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
          position: [0.95382479499149, 0.5958821734427696, -0.04823589925505284]
    - primitive_poses:
        - orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
          position: [0.95382479499149, 0.5958821734427696, 0.2517641007449472]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_top
    - primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]
      id: side_left
      primitive_poses:
        - position: [1.234142676332968, 0.181850912062394, 0.1017641007449471]
          orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
    - primitive_poses:
        - position: [0.6735069136500116, 1.009913434823145, 0.1017641007449471]
          orientation: [0, 0, 0.2932042609165571, 0.9560498215994685]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.2, 0.04, 0.34]