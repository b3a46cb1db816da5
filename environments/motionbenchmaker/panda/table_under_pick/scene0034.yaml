robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6129205197973676, 0.7901445667796018]
          position: [0.02712721087753115, 0.898073213444853, 0.3354305143680684]
      id: Can1
    - id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.08124170312095511, 0.9966944294386352]
          position: [-0.4019897139212298, 0.9315024187343338, 0.3854305143680683]
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
    - id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - orientation: [0, 0, 0.8938472520976239, 0.4483715980272687]
          position: [0.2761506401233949, 1.435899452083837, 0.3854305143680683]
    - id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.2787905527862585, 1.08646201687873, 0.4354305143680683]
          orientation: [0, 0, 0.3217809969222926, 0.946814126436491]
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      id: Object3
      primitive_poses:
        - position: [-0.2058825269572423, 0.7777091294028743, 0.4354305143680683]
          orientation: [0, 0, 0.4842683763137037, 0.8749195046988546]
    - primitive_poses:
        - orientation: [0, 0, -0.06582123026900161, 0.9978314314782207]
          position: [0.3106986971929476, 0.7171803190174959, 0.4354305143680683]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3808813764801497, 0.9246239111393272]
          position: [0.02921210169280608, 1.216916372044641, 0.4354305143680683]
    - primitive_poses:
        - orientation: [0, 0, 0.6129205197973677, 0.7901445667796018]
          position: [-0.5951760095572575, 1.75472679092905, -0.1145694856319317]
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6129205197973677, 0.7901445667796018]
          position: [-0.8189671950976418, 0.8829943174749351, -0.1145694856319317]
      id: table_leg_left_front
    - id: table_leg_right_back
      primitive_poses:
        - orientation: [0, 0, 0.6129205197973677, 0.7901445667796018]
          position: [1.051429773633848, 1.332010107130547, -0.1145694856319317]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6129205197973677, 0.7901445667796018]
          position: [0.8276385880934642, 0.4602776336764316, -0.1145694856319317]
      id: table_leg_right_front
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6129205197973677, 0.7901445667796018]
          position: [0.1162312892681034, 1.107502212302741, 0.2354305143680683]
      id: table_top
robot_model_name: panda