<?xml version='1.0'?>
<MMM>
	<Motion name='subject_id_4'>
		<Model>
			<File>mmm.xml</File>
		</Model>
		<ModelProcessorConfig type='Winter'>
			<Height>1.82</Height>
			<Mass>100</Mass>
		</ModelProcessorConfig>
		<JointOrder>
			<Joint name='BLNx_joint'/>
			<Joint name='BLNy_joint'/>
			<Joint name='BLNz_joint'/>
			<Joint name='BPx_joint'/>
			<Joint name='BPy_joint'/>
			<Joint name='BPz_joint'/>
			<Joint name='BTx_joint'/>
			<Joint name='BTy_joint'/>
			<Joint name='BTz_joint'/>
			<Joint name='BUNx_joint'/>
			<Joint name='BUNy_joint'/>
			<Joint name='BUNz_joint'/>
			<Joint name='LAx_joint'/>
			<Joint name='LAy_joint'/>
			<Joint name='LAz_joint'/>
			<Joint name='LEx_joint'/>
			<Joint name='LEz_joint'/>
			<Joint name='LHx_joint'/>
			<Joint name='LHy_joint'/>
			<Joint name='LHz_joint'/>
			<Joint name='LKx_joint'/>
			<Joint name='LSx_joint'/>
			<Joint name='LSy_joint'/>
			<Joint name='LSz_joint'/>
			<Joint name='LWx_joint'/>
			<Joint name='LWy_joint'/>
			<Joint name='LFx_joint'/>
			<Joint name='LMrot_joint'/>
			<Joint name='RAx_joint'/>
			<Joint name='RAy_joint'/>
			<Joint name='RAz_joint'/>
			<Joint name='REx_joint'/>
			<Joint name='REz_joint'/>
			<Joint name='RHx_joint'/>
			<Joint name='RHy_joint'/>
			<Joint name='RHz_joint'/>
			<Joint name='RKx_joint'/>
			<Joint name='RSx_joint'/>
			<Joint name='RSy_joint'/>
			<Joint name='RSz_joint'/>
			<Joint name='RWx_joint'/>
			<Joint name='RWy_joint'/>
			<Joint name='RFx_joint'/>
			<Joint name='RMrot_joint'/>
		</JointOrder>
		<MotionFrames>
			<MotionFrame>
				<Timestep>0</Timestep>
				<RootPosition>1142.97 -252.854 973.526</RootPosition>
				<RootRotation>-0.0735726 -0.0238353 1.64312</RootRotation>
				<JointPosition>-0.612953 0.0476239 0.212333 0.161793 0.0028466 0.0190509 -0.0479624 -0.0228922 -0.0694337 0.387513 -0.0018089 0.135106 0.158669 -0.324085 -0.165832 0.35672 -0.0738947 0.103075 0.0545089 0.135437 -0.221003 -0.154341 0.179823 -0.279305 0.0844597 -0.254741 -0.122429 0.224831 0.0616969 0.324959 -0.483339 0.308075 0.857774 0.00596291 0.0430199 0.373412 -0.021832 -0.11818 -0.083582 -0.152354 0.120838 0.373251 -0.0313812 -0.261799 </JointPosition>
				<JointVelocity>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </JointVelocity>
				<JointAcceleration>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </JointAcceleration>
			</MotionFrame>
			<MotionFrame>
				<Timestep>0.01</Timestep>
				<RootPosition>1142.89 -252.863 973.795</RootPosition>
				<RootRotation>-0.0752048 -0.0231932 1.64472</RootRotation>
				<JointPosition>-0.651594 -0.142824 0.211258 0.17367 0.000509898 0.0173047 -0.0596829 -0.0227031 -0.0701363 0.471133 0.261797 0.116722 0.155988 -0.323779 -0.172119 0.356309 -0.0834862 0.106037 0.0545055 0.139367 -0.222049 -0.151358 0.178517 -0.269665 0.0925315 -0.257984 -0.113151 0.221422 0.0603637 0.326164 -0.478189 0.309305 0.879796 0.00786525 0.0430097 0.363636 -0.0238971 -0.115228 -0.0827109 -0.163222 0.134703 0.373612 -0.021385 -0.261799 </JointPosition>
				<JointVelocity>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </JointVelocity>
				<JointAcceleration>0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 </JointAcceleration>
			</MotionFrame>
		</MotionFrames>
	</Motion>
</MMM>
