world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
          position: [0.713617959223505, 0.5260794782995077, 0.2360931784874529]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.4219892413480321, 0.9066008383994095]
          position: [0.3667144778291085, 0.8456975142454631, 0.2860931784874528]
    - primitive_poses:
        - position: [1.191657079381354, 0.7513152511557815, 0.2860931784874528]
          orientation: [0, 0, 0.1783891143759661, 0.9839600214806283]
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitive_poses:
        - orientation: [0, 0, -0.2535180828349949, 0.9673306475428496]
          position: [1.085774818041785, 0.4099718095960903, 0.3360931784874528]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - orientation: [0, 0, 0.8365215365375586, 0.5479340461304097]
          position: [0.3563908195821077, 0.6515724552733908, 0.3360931784874528]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.5471330539217621, 0.2423118237922197, 0.3360931784874528]
          orientation: [0, 0, 0.5571174680803789, 0.8304336979914219]
    - id: Object5
      primitive_poses:
        - position: [0.7071677436603115, 0.7758036527165648, 0.3360931784874528]
          orientation: [0, 0, -0.49113988800574, 0.8710807140613946]
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
          position: [0.8753409789546869, 1.588897607279815, -0.2139068215125472]
    - primitive_poses:
        - position: [0.08123979661226677, 1.165337325616897, -0.2139068215125472]
          orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
      id: table_leg_left_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
          position: [1.675399288762421, 0.08892870729968808, -0.2139068215125472]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
          position: [0.8812981064200011, -0.3346315743632301, -0.2139068215125472]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_top
      primitive_poses:
        - position: [0.8783195426873441, 0.6271330164582924, 0.1360931784874528]
          orientation: [0, 0, 0.242554481460214, 0.9701377858446535]
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda