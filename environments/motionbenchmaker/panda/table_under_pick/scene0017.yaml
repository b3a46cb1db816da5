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
    - primitive_poses:
        - position: [0.8257085524675425, 0.07114197971453433, 0.2787550893906499]
          orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - orientation: [0, 0, -0.704556438937111, 0.7096479580413497]
          position: [0.7993934530796283, 0.4723399401578222, 0.3287550893906498]
      id: Cube
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.4512415890554829, 0.8924018311874324]
          position: [1.306647367269312, 0.09052604882502124, 0.3287550893906498]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.059273526925266, -0.1249544631764103, 0.3787550893906498]
          orientation: [0, 0, 0.1300087826148909, 0.9915128422985726]
      id: Object2
    - primitive_poses:
        - position: [0.6325108255150098, 0.3641438726453311, 0.3787550893906498]
          orientation: [0, 0, -0.6282615556089179, 0.7780021964903843]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.7397472268289123, -0.2279567795883494, 0.3787550893906498]
          orientation: [0, 0, 0.06699863997667904, 0.997753066766159]
      id: Object4
    - primitive_poses:
        - position: [0.9902903960921688, 0.2120467548019098, 0.3787550893906498]
          orientation: [0, 0, -0.5775691622833675, 0.8163417561164499]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
          position: [1.57327741933723, 0.8588748370289063, -0.1712449106093502]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitive_poses:
        - position: [0.6750900955944205, 0.9159671435835487, -0.1712449106093502]
          orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
          position: [1.465436395845128, -0.837701218929734, -0.1712449106093502]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
          position: [0.5672490721023181, -0.7806089123750917, -0.1712449106093502]
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [1.070263245719774, 0.03913296232690736, 0.1787550893906497]
          orientation: [0, 0, -0.03173393081711996, 0.9994963519867865]
      id: table_top
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda