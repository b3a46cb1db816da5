robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1069968490415315, 0.9942593596719036]
          position: [0.905753399470429, 0.1619551209895134, 0.255938305623297]
      id: Can1
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - position: [0.6087925198254071, 0.6393754543386183, 0.3059383056232969]
          orientation: [0, 0, -0.09883844776097959, 0.9951034927303793]
    - id: Object1
      primitive_poses:
        - position: [1.289245006457553, 0.2981279464429178, 0.3059383056232969]
          orientation: [0, 0, -0.4550602339078029, 0.8904606580392959]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
    - primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [1.163241033391447, 0.06772061870746073, 0.355938305623297]
          orientation: [0, 0, 0.03647185872275117, 0.9993346804355925]
      id: Object2
    - id: Object3
      primitive_poses:
        - position: [0.7174102054734619, 0.4330356984736591, 0.355938305623297]
          orientation: [0, 0, 0.7430398609309921, 0.669247162913413]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
      primitive_poses:
        - position: [0.6819763416604452, -0.04230584289595662, 0.355938305623297]
          orientation: [0, 0, 0.2852177288130014, 0.9584627521039893]
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1987766757236726, 0.9800448118266052]
          position: [1.072303309010438, 0.430710220014716, 0.355938305623297]
    - primitive_poses:
        - position: [1.338455880209264, 1.173118857822924, -0.1940616943767031]
          orientation: [0, 0, 0.1069968490415314, 0.9942593596719036]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_back
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1069968490415314, 0.9942593596719036]
          position: [0.4590628664779335, 0.9816301443160246, -0.1940616943767031]
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.1069968490415314, 0.9942593596719036]
          position: [1.700156783500075, -0.4879568347807002, -0.1940616943767031]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_front
      primitive_poses:
        - orientation: [0, 0, 0.1069968490415314, 0.9942593596719036]
          position: [0.8207637697687444, -0.6794455482876001, -0.1940616943767031]
    - id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.1069968490415314, 0.9942593596719036]
          position: [1.079609824989004, 0.2468366547676623, 0.1559383056232969]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]