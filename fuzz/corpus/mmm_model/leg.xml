<?xml version='1.0' encoding='UTF-8'?>
<Robot Type='unknown type' RootNode='root_joint'>
	<RobotNode name='root_joint'>
		<Joint type='revolute'>
			<axis x='0' y='0' z='1'/>
			<limits lo='0' hi='0' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Child name='BPSegment_joint'/>
		<Child name='LHsegment_joint'/>
	</RobotNode>
	<RobotNode name='BPSegment_joint'>
		<Transform>
			<Matrix4x4 units='mm'>
				<row1 c1='1' c2='0' c3='0' c4='0' />
				<row2 c1='0' c2='1' c3='0' c4='0' />
				<row3 c1='0' c2='0' c3='1' c4='80' />
				<row4 c1='0' c2='0' c3='0' c4='1' />
			</Matrix4x4>
		</Transform>
		<Joint type='prismatic'>
			<translationdirection x='0' y='0' z='1'/>
			<limits lo='0' hi='40' units='mm'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Physics>
			<Mass unit='kg' value='0.11'/>
			<CoM location='Custom' x='0' y='3.33729e-08' z='-35.8'/>
			<InertiaMatrix>
					<row1 c1='0.000454' c2='0' c3='0'/>
					<row2 c1='0' c2='0.0003637' c3='0'/>
					<row3 c1='0' c2='0' c3='0.0004191'/>
			</InertiaMatrix>
		</Physics>
		<Sensor type='position' name='MARKER_L3'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='0' />
					<row2 c1='0' c2='1' c3='0' c4='-50' />
					<row3 c1='0' c2='0' c3='1' c4='22.278' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Child name='BPx_joint'/>
	</RobotNode>
	<RobotNode name='BPx_joint'>
		<Joint type='revolute'>
			<axis x='1' y='0' z='0'/>
			<limits lo='-0.872665' hi='0.610865' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
	</RobotNode>
	<RobotNode name='LHsegment_joint'>
		<Transform>
			<Matrix4x4 units='mm'>
				<row1 c1='1' c2='0' c3='0' c4='-52' />
				<row2 c1='0' c2='1' c3='0' c4='0' />
				<row3 c1='0' c2='0' c3='1' c4='0' />
				<row4 c1='0' c2='0' c3='0' c4='1' />
			</Matrix4x4>
		</Transform>
		<Joint type='prismatic'>
			<translationdirection x='-1' y='0' z='0'/>
			<limits lo='0' hi='52' units='mm'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Visualization>
			<File type='inventor'>./models/LHsegment_joint_visu.wrl</File>
		</Visualization>
		<Sensor type='position' name='MARKER_LASI'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='-15.7722' />
					<row2 c1='0' c2='1' c3='0' c4='43.9811' />
					<row3 c1='0' c2='0' c3='1' c4='34.9948' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Sensor type='position' name='MARKER_LHIP'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='-45.15' />
					<row2 c1='0' c2='1' c3='0' c4='3.33725e-08' />
					<row3 c1='0' c2='0' c3='1' c4='0' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Sensor type='position' name='MARKER_LPSI'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='24.5' />
					<row2 c1='0' c2='1' c3='0' c4='-60' />
					<row3 c1='0' c2='0' c3='1' c4='34.9948' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Child name='LHx_joint'/>
	</RobotNode>
	<RobotNode name='LHx_joint'>
		<Joint type='revolute'>
			<axis x='1' y='0' z='0'/>
			<limits lo='-0.872665' hi='1.65806' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Child name='LHz_joint'/>
	</RobotNode>
	<RobotNode name='LHz_joint'>
		<Joint type='revolute'>
			<axis x='0' y='0' z='1'/>
			<limits lo='-0.785398' hi='0.785398' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Child name='LHy_joint'/>
	</RobotNode>
	<RobotNode name='LHy_joint'>
		<Joint type='revolute'>
			<axis x='0' y='1' z='0'/>
			<limits lo='-0.349066' hi='1.13446' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Child name='LKsegment_joint'/>
	</RobotNode>
	<RobotNode name='LKsegment_joint'>
		<Transform>
			<Matrix4x4 units='mm'>
				<row1 c1='1' c2='0' c3='0' c4='0' />
				<row2 c1='0' c2='1' c3='0' c4='0' />
				<row3 c1='0' c2='0' c3='1' c4='-245' />
				<row4 c1='0' c2='0' c3='0' c4='1' />
			</Matrix4x4>
		</Transform>
		<Joint type='prismatic'>
			<translationdirection x='0' y='0' z='-1'/>
			<limits lo='0' hi='245' units='mm'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
		<Physics>
			<Mass unit='kg' value='0.14'/>
			<CoM location='Custom' x='-2.75474e-12' y='1.04413e-05' z='121.6'/>
			<InertiaMatrix>
					<row1 c1='3.0625' c2='0' c3='0'/>
					<row2 c1='0' c2='3.0625' c3='0'/>
					<row3 c1='0' c2='0' c3='0.636804'/>
			</InertiaMatrix>
		</Physics>
		<Visualization>
			<File type='inventor'>./models/LKsegment_joint_visu.wrl</File>
		</Visualization>
		<Sensor type='position' name='MARKER_LKNE'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='-26.7885' />
					<row2 c1='0' c2='1' c3='0' c4='3.33725e-08' />
					<row3 c1='0' c2='0' c3='1' c4='1.58173' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Sensor type='position' name='MARKER_LTHI'>
			<Transform>
				<Matrix4x4 units='mm'>
					<row1 c1='1' c2='0' c3='0' c4='-32.78' />
					<row2 c1='0' c2='1' c3='0' c4='5.71972e-05' />
					<row3 c1='0' c2='0' c3='1' c4='61.28' />
					<row4 c1='0' c2='0' c3='0' c4='1' />
				</Matrix4x4>
			</Transform>
		</Sensor>
		<Child name='LKx_joint'/>
	</RobotNode>
	<RobotNode name='LKx_joint'>
		<Joint type='revolute'>
			<axis x='1' y='0' z='0'/>
			<limits lo='-2.26893' hi='0' units='radian'/>
			<MaxAcceleration value='-1'/>
			<MaxVelocity value='-1'/>
			<MaxTorque value='-1'/>
		</Joint>
	</RobotNode>
</Robot>
