fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
name: ""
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [0.8634665787899712, -0.2472889579529259, 0.2892198876658336]
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [0.7994791481558463, 0.1647444766892413, 0.3392198876658335]
          orientation: [0, 0, -0.8005390116346638, 0.5992806444821956]
      id: Cube
    - primitive_poses:
        - orientation: [0, 0, -0.2121160921810206, 0.9772444747543231]
          position: [1.208304099006515, -0.4108709656288988, 0.3392198876658335]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      id: Object1
    - primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
      id: Object2
      primitive_poses:
        - position: [0.9273212104350299, -0.4935908172794888, 0.3892198876658335]
          orientation: [0, 0, -0.6186997610334798, 0.7856275235104198]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.7229106258039949, 0.1056852093017927, 0.3892198876658335]
          orientation: [0, 0, -0.5672276994901618, 0.823561009841468]
      id: Object3
    - id: Object4
      primitive_poses:
        - orientation: [0, 0, -0.7890628349986234, 0.6143124957413251]
          position: [0.5281127444066973, -0.3368023981277024, 0.3892198876658335]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - orientation: [0, 0, -0.3972606903456243, 0.9177058046597057]
          position: [1.095877631129967, -0.1194614045594597, 0.3892198876658335]
      id: Object5
    - primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [1.748509495161978, 0.3206678677190561, -0.1607801123341665]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_back
    - id: table_leg_left_front
      primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [0.9098462087121254, 0.6472316317240853, -0.1607801123341665]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [1.131666829819145, -1.26347389557511, -0.1607801123341665]
    - id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [0.2930035433692926, -0.9369101315700809, -0.1607801123341665]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, -0.1845967279566571, 0.9828143507436671]
          position: [1.020756519265636, -0.3081211319255124, 0.1892198876658335]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box