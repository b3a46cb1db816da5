world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
          position: [0.3463766240648713, 0.5185987415010942, -0.4006400721645104]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
          position: [0.2621136735713223, 0.5725802371305198, -0.5106400721645105]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
          position: [0.4509144667631659, 0.8672907060489662, -0.1506400721645104]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitive_poses:
        - position: [0.3160567573404205, 0.6567832282500758, 0.3993599278354897]
          orientation: [-0.1837512297258601, 0.3359409276827123, 0.4433058388164351, 0.8104684521640368]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: side_cap
    - id: side_front
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
      primitive_poses:
        - position: [0.07331288037947863, 0.2778697682120732, -0.2506400721645105]
          orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
          position: [0.556824142489769, 0.3837794439386761, -0.1506400721645104]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [-0.03259679534712422, 0.7613810303223634, -0.1506400721645104]
          orientation: [0, 0, 0.4798797569751291, 0.87733426859179]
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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
robot_model_name: panda
name: ""