world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.2117317495703254, -1.272645034966033, 0.6799999999999999]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [-0.01970762174256235, -1.152664206258353, 0.6799999999999999]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.3146900486498023, -0.7959915433588566, 0.6799999999999999]
    - primitive_poses:
        - position: [0.05732868280917158, -1.337232438021869, 0.08000000000000007]
          orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1690446327819363, -1.073708404431374, 0.08000000000000007]
          orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
    - primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.2518283669755804, -0.822286829172973, 0.08000000000000007]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4026450402268547, -1.192785263324169, 0.3800000000000001]
          orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.1547140476588045, -1.07970294389739, 0.3800000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.6347738087455359, -0.6620992622106436, 0.3800000000000001]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: shelf_bottom
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.4362056053581018, -1.287143157180747, 0]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.4362056053581018, -1.287143157180747, 0.3]
    - primitive_poses:
        - position: [0.4362056053581018, -1.287143157180747, 0.6000000000000001]
          orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.4362056053581018, -1.287143157180747, 0.9000000000000001]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_top
    - id: side_left
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - position: [-0.02506428902980629, -1.480094147153248, 0.12]
          orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
    - id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.5541200321478181, 0.832436778363679]
          position: [0.8974754997460097, -1.094192167208246, 0.12]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
name: ""
robot_model_name: panda